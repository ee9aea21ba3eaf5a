#include <minder/core/track/assignment.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace minder::core::track {
namespace {

// e-maxx Hungarian for n <= m on a dense matrix a (1-based), returns p[j] = row of column j.
std::vector<int> hungarian(const std::vector<std::vector<double>>& a, int n, int m) {
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> u(n + 1, 0.0), v(m + 1, 0.0);
  std::vector<int> p(m + 1, 0), way(m + 1, 0);
  for (int i = 1; i <= n; ++i) {
    p[0] = i;
    int j0 = 0;
    std::vector<double> minv(m + 1, inf);
    std::vector<char> used(m + 1, 0);
    do {
      used[j0] = 1;
      const int i0 = p[j0];
      double delta = inf;
      int j1 = 0;
      for (int j = 1; j <= m; ++j) {
        if (used[j]) continue;
        const double cur = a[i0][j] - u[i0] - v[j];
        if (cur < minv[j]) {
          minv[j] = cur;
          way[j] = j0;
        }
        if (minv[j] < delta) {
          delta = minv[j];
          j1 = j;
        }
      }
      for (int j = 0; j <= m; ++j) {
        if (used[j]) {
          u[p[j]] += delta;
          v[j] -= delta;
        } else {
          minv[j] -= delta;
        }
      }
      j0 = j1;
    } while (p[j0] != 0);
    do {
      const int j1 = way[j0];
      p[j0] = p[j1];
      j0 = j1;
    } while (j0 != 0);
  }
  return p;
}

}  // namespace

std::vector<std::optional<int>> assign(const std::vector<std::vector<double>>& cost, double max_cost) {
  const int rows = static_cast<int>(cost.size());
  std::vector<std::optional<int>> out(static_cast<std::size_t>(rows));
  if (rows == 0 || cost.front().empty()) return out;
  const int cols = static_cast<int>(cost.front().size());
  auto allowed = [&](int r, int c) {
    const double x = cost[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)];
    return std::isfinite(x) && x <= max_cost;
  };
  // Gated pairs cost more than any set of allowed ones, so the solver only takes one when it
  // must fill the square; such pairs are dropped afterwards. `big` must stay finite (an infinite
  // cost would stall the solver), so it is derived from the allowed costs, not from max_cost.
  double top = 0.0;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c)
      if (allowed(r, c)) top = std::max(top, std::abs(cost[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)]));
  const double big = (top + 1.0) * (std::max(rows, cols) + 1);
  const bool transpose = rows > cols;
  const int n = transpose ? cols : rows;
  const int m = transpose ? rows : cols;
  std::vector<std::vector<double>> a(static_cast<std::size_t>(n + 1), std::vector<double>(static_cast<std::size_t>(m + 1), 0.0));
  for (int i = 1; i <= n; ++i)
    for (int j = 1; j <= m; ++j) {
      const int r = transpose ? j - 1 : i - 1;
      const int c = transpose ? i - 1 : j - 1;
      a[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] =
          allowed(r, c) ? cost[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)] : big;
    }
  const std::vector<int> p = hungarian(a, n, m);
  for (int j = 1; j <= m; ++j) {
    if (p[static_cast<std::size_t>(j)] == 0) continue;
    const int r = transpose ? j - 1 : p[static_cast<std::size_t>(j)] - 1;
    const int c = transpose ? p[static_cast<std::size_t>(j)] - 1 : j - 1;
    if (allowed(r, c)) out[static_cast<std::size_t>(r)] = c;
  }
  return out;
}

}  // namespace minder::core::track
