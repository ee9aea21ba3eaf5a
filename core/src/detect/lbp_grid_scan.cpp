#include "lbp_grid_scan.hpp"

#include <algorithm>
#include <cstdint>

namespace minder::core::detail {

namespace {
// OpenCV's working size of a level: corners x < level.width - window.width (not <=), likewise y.
cv::Size working_size(cv::Size level, cv::Size window) {
  return {std::max(level.width - window.width, 0), std::max(level.height - window.height, 0)};
}
}  // namespace

std::vector<cv::Point> grid_hits(const LbpWindowClassifier::Bound& cascade, cv::Size level, cv::Size window,
                                 int step, int stages) {
  const cv::Size area = working_size(level, window);
  const int wanted = stages > 0 ? std::min(stages, cascade.stage_count()) : cascade.stage_count();
  std::vector<cv::Point> out;
  for (int y = 0; y < area.height; y += step)
    for (int x = 0; x < area.width; x += step) {
      const int passed = cascade.stages_passed({x, y}, wanted);
      if (passed == wanted) out.emplace_back(x, y);
      // OpenCV's own shortcut: after a window the first stage refuses, the next is not tried.
      if (passed == 0) x += step;
    }
  return out;
}

std::vector<cv::Point> refine_hits(const LbpWindowClassifier::Bound& cascade, cv::Size level, cv::Size window,
                                   const std::vector<cv::Point>& seeds, int radius, int step) {
  // Every corner whose window lies inside the level (one more than OpenCV's working size).
  const cv::Size area(level.width - window.width + 1, level.height - window.height + 1);
  std::vector<cv::Point> out;
  if (area.width <= 0 || area.height <= 0) return out;
  // Candidates marked on the step grid first, so that overlapping neighbourhoods cost once.
  const cv::Size cells((area.width + step - 1) / step, (area.height + step - 1) / step);
  cv::Mat todo = cv::Mat::zeros(cells, CV_8UC1);
  for (const cv::Point& s : seeds) {
    // The grid cells within `radius` pixels of the seed.
    const int cx0 = std::max(0, (s.x - radius + step - 1) / step), cy0 = std::max(0, (s.y - radius + step - 1) / step);
    const int cx1 = std::min(cells.width - 1, (s.x + radius) / step), cy1 = std::min(cells.height - 1, (s.y + radius) / step);
    for (int cy = cy0; cy <= cy1; ++cy) {
      auto* row = todo.ptr<std::uint8_t>(cy);
      for (int cx = cx0; cx <= cx1; ++cx) row[cx] = 1;
    }
  }
  for (int cy = 0; cy < cells.height; ++cy) {
    const auto* row = todo.ptr<std::uint8_t>(cy);
    for (int cx = 0; cx < cells.width; ++cx)
      if (row[cx] != 0 && cascade.accepts({cx * step, cy * step})) out.emplace_back(cx * step, cy * step);
  }
  return out;
}

}  // namespace minder::core::detail
