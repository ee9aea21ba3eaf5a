// The naive baseline tracker of the pipeline benchmark (minder-eval pipeline): no motion model, no
// appearance, no memory. Each frame, every detection takes the id of the nearest box of the
// previous frame (greedy, nearest pair first) when their centres are within `gate_widths`
// widths of the old box; any other detection starts a new id. A face with no detection on a
// frame has no track on that frame, and its id is gone.
// Tracks come out confirmed (the baseline believes every detection). Ids start at 1 and are
// never reused. Not thread-safe: one owner.
#pragma once

#include <minder/core/types.hpp>

#include <vector>

namespace minder::core::track {

class NearestBoxTracker {
 public:
  explicit NearestBoxTracker(double gate_widths = 1.0) : gate_widths_(gate_widths) {}

  // The tracks of this frame, one per detection, in detection order.
  std::vector<Track> update(const std::vector<Detection>& detections);

 private:
  double gate_widths_;
  std::vector<Track> previous_;
  int next_id_ = 1;
};

}  // namespace minder::core::track
