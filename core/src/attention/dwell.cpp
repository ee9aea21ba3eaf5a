#include <minder/core/attention/dwell.hpp>

#include <algorithm>

namespace minder::core::attention {
namespace {

AttentionEvent end_event(int track_id, const AttentionTarget& target, double since, double t) {
  return {AttentionEventKind::end, track_id, target, t, (t - since) * 1000.0};
}

}  // namespace

double DwellTracker::update(int track_id, const std::optional<AttentionTarget>& target, double t,
                            std::vector<AttentionEvent>& events) {
  const auto it = looking_.find(track_id);
  if (it != looking_.end() && target && it->second.target.object_id == target->object_id) {
    it->second.target.angle_deg = target->angle_deg;
    return (t - it->second.since) * 1000.0;
  }
  if (it != looking_.end()) {
    events.push_back(end_event(track_id, it->second.target, it->second.since, t));
    looking_.erase(it);
  }
  if (!target) return 0.0;
  looking_.emplace(track_id, Looking{*target, t});
  events.push_back({AttentionEventKind::start, track_id, *target, t, 0.0});
  return 0.0;
}

void DwellTracker::retain(const std::vector<int>& alive, double t, std::vector<AttentionEvent>& events) {
  for (auto it = looking_.begin(); it != looking_.end();) {
    if (std::find(alive.begin(), alive.end(), it->first) != alive.end()) {
      ++it;
      continue;
    }
    events.push_back(end_event(it->first, it->second.target, it->second.since, t));
    it = looking_.erase(it);
  }
}

}  // namespace minder::core::attention
