#include <minder/core/track/refresh_scheduler.hpp>

#include <algorithm>
#include <stdexcept>
#include <tuple>

namespace minder::core::track {

RefreshScheduler::RefreshScheduler(int budget, int min_interval) : budget_(budget), min_interval_(min_interval) {
  if (budget < 0) throw std::invalid_argument("refresh budget must be >= 0");
  if (min_interval < 1) throw std::invalid_argument("refresh interval must be >= 1");
}

std::vector<int> RefreshScheduler::select(const std::vector<int>& ids) {
  const std::uint64_t now = frame_++;
  std::map<int, std::uint64_t> kept;
  // (never refreshed first, then oldest refresh, then id): the order tracks are served in.
  std::vector<std::tuple<bool, std::uint64_t, int>> eligible;
  for (const int id : ids) {
    const auto it = last_.find(id);
    if (it == last_.end()) {
      eligible.emplace_back(false, 0, id);
      continue;
    }
    kept.insert(*it);
    if (now - it->second >= static_cast<std::uint64_t>(min_interval_)) eligible.emplace_back(true, it->second, id);
  }
  std::sort(eligible.begin(), eligible.end());
  if (budget_ > 0 && eligible.size() > static_cast<std::size_t>(budget_)) eligible.resize(static_cast<std::size_t>(budget_));
  std::vector<int> chosen;
  for (const int id : ids) {
    const bool picked = std::any_of(eligible.begin(), eligible.end(), [id](const auto& e) { return std::get<2>(e) == id; });
    if (!picked) continue;
    chosen.push_back(id);
    kept[id] = now;
  }
  last_ = std::move(kept);
  return chosen;
}

}  // namespace minder::core::track
