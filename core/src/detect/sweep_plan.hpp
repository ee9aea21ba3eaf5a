// Cutting one multi-scale cascade scan into slices of similar cost, so that a full-frame scan
// can be spread over several frames (one slice per frame) instead of stalling one frame.
// Cost model: the windows the cascade visits, with CascadeScanner's octave stepping (a level
// whose window is d pixels wide steps 2 d / window pixels). Pure functions, thread-safe.
#pragma once

#include <minder/core/face_detector.hpp>

#include <vector>

namespace minder::core::detail {

// Window sides, in pixels of the frame, of the levels a cascade with a `window`-pixel window
// scans on the frame resized by `proposal_scale` at factors scale_factor^k, between `lo` and
// `hi` (frame pixels, inclusive). Ascending.
[[nodiscard]] std::vector<double> cascade_levels(int window, double scale_factor, double proposal_scale,
                                                 int lo, int hi);

// Windows visited at one level of side `side` (frame pixels) over an area of `size`.
[[nodiscard]] double level_cost(cv::Size size, double side, int window);

// At most `pieces` slices covering every level over the whole frame of `size`: runs of the
// largest levels share one whole-frame slice while their cost fits the per-slice budget; a
// level above the budget alone is cut into horizontal bands that overlap by one window, so a
// face at that level lies wholly inside some band. The budget is the total / `pieces`, raised
// until the plan fits. Size bounds of neighbouring slices meet halfway (geometrically) between
// two levels, so every level belongs to exactly one size range. Fewer than two pieces, or no
// level: one slice, the whole frame, no bounds.
[[nodiscard]] std::vector<ScanSlice> plan_level_sweep(cv::Size size, const std::vector<double>& levels,
                                                      int window, int lo, int hi, int pieces);

}  // namespace minder::core::detail
