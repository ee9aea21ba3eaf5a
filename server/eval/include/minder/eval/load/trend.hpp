// The least-squares slope of a sampled series, for `minder-eval load`'s "memory is flat" figure.
#pragma once

#include <utility>
#include <vector>

namespace minder::eval::load {

// Slope of (t, y) samples in y-units per t-unit by ordinary least squares; 0 for fewer than two
// samples or samples all at one t.
[[nodiscard]] inline double least_squares_slope(const std::vector<std::pair<double, double>>& samples) {
  if (samples.size() < 2) return 0;
  double mt = 0, my = 0;
  for (const auto& [t, y] : samples) mt += t, my += y;
  mt /= static_cast<double>(samples.size());
  my /= static_cast<double>(samples.size());
  double num = 0, den = 0;
  for (const auto& [t, y] : samples) num += (t - mt) * (y - my), den += (t - mt) * (t - mt);
  return den > 0 ? num / den : 0;
}

}  // namespace minder::eval::load
