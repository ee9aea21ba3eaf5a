// Global assignment (Hungarian / Kuhn-Munkres, O(n^3)) of rows to columns at minimum total cost,
// with a gate: a pair whose cost is not finite (or is above `max_cost`) is never assigned, and
// gated pairs never distort the choice among the allowed ones. Pure; thread-safe.
#pragma once

#include <optional>
#include <vector>

namespace minder::core::track {

// cost[r][c]; all rows have the same length. Returns, for each row, its column or nullopt.
[[nodiscard]] std::vector<std::optional<int>> assign(const std::vector<std::vector<double>>& cost,
                                                     double max_cost);

}  // namespace minder::core::track
