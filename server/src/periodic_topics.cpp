#include <minder/server/periodic_topics.hpp>

namespace minder::server {

PeriodicTopics::Due PeriodicTopics::on_frame(double t, const std::vector<hw::LinkState>& links) {
  std::vector<hw::LinkStatus> statuses;
  statuses.reserve(links.size());
  for (const auto& l : links) statuses.push_back(l.status);
  // The tolerance keeps a 30 fps source (t in steps of 1/30) on a 1 s beat despite rounding.
  const bool tick = !started_ || t - last_t_ >= period_s_ - 1e-9 || t < last_t_;
  const bool changed = statuses != last_statuses_;
  last_statuses_ = std::move(statuses);
  if (tick) {
    started_ = true;
    last_t_ = t;
  }
  return {tick || changed, tick};
}

}  // namespace minder::server
