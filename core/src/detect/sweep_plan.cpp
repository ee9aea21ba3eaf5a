#include "sweep_plan.hpp"

#include <algorithm>
#include <cmath>

namespace minder::core::detail {

std::vector<double> cascade_levels(int window, double scale_factor, double proposal_scale, int lo, int hi) {
  // The factors detectMultiScale itself visits (1, f, f^2, ...), their windows rounded as it
  // rounds them, in pixels of the resized frame, mapped back to frame pixels.
  std::vector<double> levels;
  for (double f = 1.0;; f *= scale_factor) {
    const double side = cvRound(window * f) / proposal_scale;
    if (side > hi) break;
    if (side >= lo) levels.push_back(side);
  }
  return levels;
}

double level_cost(cv::Size size, double side, int window) {
  if (size.width < side || size.height < side) return 0.0;
  const double step = 2.0 * side / window;
  return ((size.width - side) / step + 1.0) * ((size.height - side) / step + 1.0);
}

namespace {

struct Planner {
  cv::Size size;
  const std::vector<double>& levels;
  int window, lo, hi;

  // Size bounds of the run of levels a..b (indices, a <= b).
  [[nodiscard]] std::pair<int, int> bounds(std::size_t a, std::size_t b) const {
    const int min = a == 0 ? lo : static_cast<int>(std::floor(std::sqrt(levels[a - 1] * levels[a]))) + 1;
    const int max = b + 1 == levels.size() ? hi : static_cast<int>(std::floor(std::sqrt(levels[b] * levels[b + 1])));
    return {min, max};
  }

  // Horizontal bands over which level `side` costs at most `budget` each (as few as that takes).
  [[nodiscard]] std::vector<cv::Rect> bands(double side, double budget) const {
    const int overlap = static_cast<int>(std::ceil(side)) + 1;
    std::vector<cv::Rect> out;
    for (int m = 2;; ++m) {
      out.clear();
      double worst = 0.0;
      for (int i = 0; i < m; ++i) {
        const int y0 = i * size.height / m;
        const int y1 = std::min(size.height, (i + 1) * size.height / m + overlap);
        out.emplace_back(0, y0, size.width, y1 - y0);
        worst = std::max(worst, level_cost(out.back().size(), side, window));
      }
      // Bands no taller than two windows gain nothing from further cuts.
      if (worst <= budget || size.height / m <= overlap) return out;
    }
  }

  [[nodiscard]] std::vector<ScanSlice> plan(double budget) const {
    const cv::Rect frame(0, 0, size.width, size.height);
    std::vector<ScanSlice> out;
    for (std::size_t end = levels.size(); end > 0;) {
      const std::size_t b = end - 1;
      double cost = level_cost(size, levels[b], window);
      if (cost > budget) {
        const auto [min, max] = bounds(b, b);
        for (const cv::Rect& band : bands(levels[b], budget)) out.push_back({band, min, max});
        end = b;
        continue;
      }
      std::size_t a = b;
      while (a > 0 && cost + level_cost(size, levels[a - 1], window) <= budget)
        cost += level_cost(size, levels[--a], window);
      const auto [min, max] = bounds(a, b);
      out.push_back({frame, min, max});
      end = a;
    }
    return out;
  }
};

}  // namespace

std::vector<ScanSlice> plan_level_sweep(cv::Size size, const std::vector<double>& levels, int window, int lo,
                                        int hi, int pieces) {
  const cv::Rect frame(0, 0, size.width, size.height);
  if (pieces < 2 || levels.empty()) return {ScanSlice{frame}};
  const Planner planner{size, levels, window, lo, hi};
  double total = 0.0;
  for (double side : levels) total += level_cost(size, side, window);
  // The budget grows until the plan fits; at the total cost it is one slice, so this ends.
  for (double budget = total / pieces;; budget *= 1.05) {
    auto slices = planner.plan(budget);
    if (static_cast<int>(slices.size()) <= pieces) return slices;
  }
}

}  // namespace minder::core::detail
