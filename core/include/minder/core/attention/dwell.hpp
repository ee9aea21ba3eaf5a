// Dwell per person and target: how long each track has looked at the same target, with start
// and end events. Explicit state; not thread-safe (the attention stage owns one).
#pragma once

#include <minder/core/types.hpp>

#include <map>
#include <optional>
#include <vector>

namespace minder::core::attention {

class DwellTracker {
 public:
  // Records `target` (empty = none) for `track_id` at time `t` seconds and appends the start/end
  // events a change causes. Returns the dwell on the current target in ms (0 without one).
  double update(int track_id, const std::optional<AttentionTarget>& target, double t,
                std::vector<AttentionEvent>& events);

  // Ends the attention of every track not in `alive` (lost or gone) at time `t`.
  void retain(const std::vector<int>& alive, double t, std::vector<AttentionEvent>& events);

 private:
  struct Looking {
    AttentionTarget target;
    double since = 0.0;
  };
  std::map<int, Looking> looking_;
};

}  // namespace minder::core::attention
