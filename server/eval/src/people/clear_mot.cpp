#include <minder/eval/people/clear_mot.hpp>

#include <minder/core/track/assignment.hpp>

#include <limits>
#include <optional>

namespace minder::core::people {

double ClearMotResult::mota() const {
  if (objects == 0) return 0.0;
  return 1.0 - static_cast<double>(id_switches + misses + false_positives) / static_cast<double>(objects);
}

double ClearMotResult::motp_m() const {
  return distance_count == 0 ? 0.0 : distance_sum_m / static_cast<double>(distance_count);
}

void ClearMotScore::add(const std::vector<Labelled>& truth, const std::vector<Labelled>& tracks) {
  r_.objects += static_cast<long long>(truth.size());
  std::vector<std::optional<std::size_t>> person_of(tracks.size());  // track index -> truth index
  std::vector<bool> person_taken(truth.size(), false);
  const auto distance = [&](std::size_t e, std::size_t g) { return (tracks[e].position - truth[g].position).norm(); };

  for (std::size_t e = 0; e < tracks.size(); ++e) {
    const auto prev = previous_.find(tracks[e].id);
    if (prev == previous_.end()) continue;
    for (std::size_t g = 0; g < truth.size(); ++g)
      if (truth[g].id == prev->second && !person_taken[g] && distance(e, g) < gate_m_) {
        person_of[e] = g;
        person_taken[g] = true;
      }
  }
  constexpr double kGated = std::numeric_limits<double>::infinity();
  std::vector<std::vector<double>> cost(tracks.size(), std::vector<double>(truth.size(), kGated));
  for (std::size_t e = 0; e < tracks.size(); ++e)
    for (std::size_t g = 0; g < truth.size(); ++g)
      if (!person_of[e] && !person_taken[g] && distance(e, g) < gate_m_) cost[e][g] = distance(e, g);
  if (!tracks.empty() && !truth.empty()) {
    const auto rows = track::assign(cost, std::numeric_limits<double>::max());
    for (std::size_t e = 0; e < tracks.size(); ++e)
      if (rows[e]) {
        person_of[e] = static_cast<std::size_t>(*rows[e]);
        person_taken[*person_of[e]] = true;
      }
  }

  std::map<int, int> matched;  // track id -> person id, this scan
  for (std::size_t e = 0; e < tracks.size(); ++e) {
    if (!person_of[e]) {
      ++r_.false_positives;
      continue;
    }
    const int track_id = tracks[e].id, person_id = truth[*person_of[e]].id;
    const auto prev = previous_.find(track_id);
    bool person_had_other = false;
    for (const auto& [t, p] : previous_) person_had_other |= p == person_id;
    const bool same = prev != previous_.end() ? prev->second == person_id : !person_had_other;
    ++(same ? r_.matches : r_.id_switches);
    r_.distance_sum_m += distance(e, *person_of[e]);
    ++r_.distance_count;
    matched[track_id] = person_id;
  }
  for (std::size_t g = 0; g < truth.size(); ++g) r_.misses += !person_taken[g];

  // Pairings not contradicted by this scan's matches are remembered for later scans.
  for (auto it = previous_.begin(); it != previous_.end();) {
    bool stale = matched.count(it->first) != 0;
    for (const auto& [t, p] : matched) stale |= p == it->second;
    it = stale ? previous_.erase(it) : std::next(it);
  }
  for (const auto& [t, p] : matched) previous_[t] = p;
}

}  // namespace minder::core::people
