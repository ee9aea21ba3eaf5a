// When the stream's `devices` and `status` topics publish: both once a second of frame time, and
// `devices` also at once when any link's status changes (a link going down must not wait for the
// next tick). A source that restarts rewinds its clock; that counts as due.
// Not thread-safe: one frame at a time (the perception strand).
#pragma once

#include <vector>

#include <minder/hardware/link_state.hpp>

namespace minder::server {

class PeriodicTopics {
 public:
  struct Due {
    bool devices = false;
    bool status = false;
  };

  explicit PeriodicTopics(double period_s = 1.0) : period_s_(period_s) {}

  // Called once per processed frame with its time and the links' current states.
  [[nodiscard]] Due on_frame(double t, const std::vector<hw::LinkState>& links);

 private:
  double period_s_;
  double last_t_ = 0;
  bool started_ = false;
  std::vector<hw::LinkStatus> last_statuses_;
};

}  // namespace minder::server
