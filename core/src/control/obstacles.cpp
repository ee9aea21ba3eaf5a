#include <minder/core/control/obstacles.hpp>

#include <algorithm>
#include <cmath>

namespace minder::core::control {
namespace {

constexpr double kSectorDeg = 360.0 / kObstacleSectors;

double sector_bearing(std::size_t k) {
  const double b = static_cast<double>(k) * kSectorDeg;
  return b > 180.0 ? b - 360.0 : b;
}

double angle_diff(double a, double b) {
  double d = std::fmod(a - b + 540.0, 360.0) - 180.0;
  return std::abs(d);
}

}  // namespace

ObstacleDecision assess_obstacles(const SectorMap& sectors, std::optional<double> target_bearing_deg,
                                  const ObstacleParams& p) {
  ObstacleDecision d;
  double left_clear = p.slow_m, right_clear = p.slow_m;  // nearest on each side of the cone
  for (std::size_t k = 0; k < kObstacleSectors; ++k) {
    const double bearing = sector_bearing(k);
    if (!sectors[k] || std::abs(bearing) > p.cone_half_deg) continue;
    // The followed person stands in the sonar cone too; they are the goal, not an obstacle,
    // as long as they are not closer than the stop range.
    if (target_bearing_deg && angle_diff(bearing, *target_bearing_deg) <= p.ignore_bearing_deg &&
        *sectors[k] >= p.stop_m)
      continue;
    const double r = *sectors[k];
    if (!d.range_m || r < *d.range_m) {
      d.range_m = r;
      d.sector = k;
    }
    if (bearing > 0) left_clear = std::min(left_clear, r);
    if (bearing < 0) right_clear = std::min(right_clear, r);
    if (bearing == 0) left_clear = right_clear = std::min({left_clear, right_clear, r});
  }
  if (!d.range_m || *d.range_m >= p.slow_m) return d;
  const double r = *d.range_m;
  d.blocked = r <= p.stop_m;
  d.speed_scale = d.blocked ? 0.0 : (r - p.stop_m) / (p.slow_m - p.stop_m);
  // Steer toward the side with more room, harder the closer the obstacle.
  const double urgency = 1.0 - std::clamp((r - p.stop_m) / (p.slow_m - p.stop_m), 0.0, 1.0);
  if (left_clear != right_clear) d.steer_dps = (left_clear > right_clear ? 1.0 : -1.0) * p.steer_dps * urgency;
  return d;
}

}  // namespace minder::core::control
