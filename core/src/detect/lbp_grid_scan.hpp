// The two passes of a coarse-to-fine LBP scan over one pyramid level, on LbpWindowClassifier's
// own evaluator. Pure functions over a bound classifier (read-only): thread-safe.
#pragma once

#include "lbp_window_classifier.hpp"

#include <vector>

namespace minder::core::detail {

// Window corners of a level image of `level` size that pass the first `stages` stages (0 = all),
// visited as detectMultiScale visits a level: rows and columns `step` apart from 0 while the
// corner is below level - window (OpenCV's working size, whose last corner it never tries), and
// the column after a window that fails the first stage skipped. With every stage and step 2
// (scale < 2) or 1 (scale >= 2) these are exactly the windows OpenCV accepts on that level.
// Row-major order.
[[nodiscard]] std::vector<cv::Point> grid_hits(const LbpWindowClassifier::Bound& cascade, cv::Size level,
                                               cv::Size window, int step, int stages);

// Corners the whole cascade accepts among those on the `step` grid (multiples of `step`) within
// `radius` pixels (each axis) of some `seeds` corner whose window lies inside the level; each
// tried once. Row-major order.
[[nodiscard]] std::vector<cv::Point> refine_hits(const LbpWindowClassifier::Bound& cascade, cv::Size level,
                                                 cv::Size window, const std::vector<cv::Point>& seeds,
                                                 int radius, int step);

}  // namespace minder::core::detail
