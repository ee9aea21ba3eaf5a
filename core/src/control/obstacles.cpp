#include <minder/core/control/obstacles.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace minder::core::control {
namespace {

constexpr double kSectorDeg = 360.0 / kObstacleSectors;

}  // namespace

double sector_bearing_deg(std::size_t k) {
  const double b = static_cast<double>(k) * kSectorDeg;
  return b > 180.0 ? b - 360.0 : b;
}

std::size_t sector_of_bearing(double bearing_deg) {
  const double turns = std::round(std::fmod(bearing_deg, 360.0) / kSectorDeg);
  const auto k = static_cast<long>(turns) % static_cast<long>(kObstacleSectors);
  return static_cast<std::size_t>(k < 0 ? k + static_cast<long>(kObstacleSectors) : k);
}

double bearing_gap_deg(double a_deg, double b_deg) {
  const double d = std::fmod(std::fmod(a_deg - b_deg, 360.0) + 540.0, 360.0) - 180.0;
  return std::abs(d);
}

namespace {

struct InTheWay {
  std::optional<double> range_m;
  std::optional<std::size_t> sector;
  double left_clear, right_clear;  // nearest on each side of the direction of travel
  bool beside_left = false, beside_right = false;  // right beside the body, clear of its path
};

// Whether an obstacle `off_deg` off the direction of travel, `range_m` from the body's edge, may
// lie in the body's path: anywhere in its sector, less than body_half_m + pass_clear_m off the line.
bool in_body_path(double off_deg, double range_m, const ObstacleParams& p) {
  constexpr double kRad = std::numbers::pi / 180.0;
  const double nearest_off_deg = std::max(0.0, off_deg - kSectorDeg / 2.0);
  if (nearest_off_deg >= 90.0) return false;
  return (range_m + p.body_half_m) * std::sin(nearest_off_deg * kRad) < p.body_half_m + p.pass_clear_m;
}

// The nearest obstacle in the way of motion toward `direction_deg` (0 forward, 180 backward):
// within the cone about it, or beside the body (within beside_half_deg, closer than beside_stop_m)
// and, when `drive_past` (going forward: the turn toward it is what is refused), in its path. What
// is beside the body but clear of its path is noted by side.
InTheWay in_the_way(const SectorMap& sectors, double direction_deg, std::optional<double> target_bearing_deg,
                    bool drive_past, const ObstacleParams& p) {
  InTheWay w{std::nullopt, std::nullopt, p.slow_m, p.slow_m};
  for (std::size_t k = 0; k < kObstacleSectors; ++k) {
    if (!sectors[k]) continue;
    const double r = *sectors[k];
    const double off = bearing_gap_deg(sector_bearing_deg(k), direction_deg);
    // Left and right of the direction of travel (CCW of it is left going forward).
    const double side = std::remainder(sector_bearing_deg(k) - direction_deg, 360.0);
    if (off > p.cone_half_deg) {
      if (off > p.beside_half_deg || r > p.beside_stop_m) continue;
      if (drive_past && !in_body_path(off, r, p)) {
        (side > 0 ? w.beside_left : w.beside_right) = true;
        (side > 0 ? w.left_clear : w.right_clear) = std::min(side > 0 ? w.left_clear : w.right_clear, r);
        continue;
      }
    }
    // The followed person stands in the cone too; they are the goal, not an obstacle, as long as
    // they are not closer than the stop range.
    if (target_bearing_deg && bearing_gap_deg(sector_bearing_deg(k), *target_bearing_deg) <= p.ignore_bearing_deg &&
        r >= p.stop_m)
      continue;
    if (!w.range_m || r < *w.range_m) w.range_m = r, w.sector = k;
    if (side > 0) w.left_clear = std::min(w.left_clear, r);
    if (side < 0) w.right_clear = std::min(w.right_clear, r);
    if (side == 0) w.left_clear = w.right_clear = std::min({w.left_clear, w.right_clear, r});
  }
  return w;
}

// 1 at slow_m and beyond, 0 at stop_m and closer, linear between.
double speed_scale_at(double range_m, const ObstacleParams& p) {
  return std::clamp((range_m - p.stop_m) / (p.slow_m - p.stop_m), 0.0, 1.0);
}

}  // namespace

ObstacleDecision assess_obstacles(const SectorMap& sectors, std::optional<double> target_bearing_deg,
                                  const ObstacleParams& p) {
  ObstacleDecision d;
  // Backing up: nothing is followed behind the robot, nothing is steered around, and nothing right
  // beside the body is driven past (backing does not hold its turn).
  if (const auto behind = in_the_way(sectors, 180.0, std::nullopt, false, p).range_m)
    d.reverse_scale = speed_scale_at(*behind, p);
  const InTheWay ahead = in_the_way(sectors, 0.0, target_bearing_deg, true, p);
  d.range_m = ahead.range_m, d.sector = ahead.sector;
  d.no_turn_left = ahead.beside_left, d.no_turn_right = ahead.beside_right;
  if (!d.range_m || *d.range_m >= p.slow_m) return d;
  const double r = *d.range_m;
  d.blocked = r <= p.stop_m;
  d.speed_scale = speed_scale_at(r, p);
  // Steer toward the side with more room, harder the closer the obstacle.
  const double urgency = 1.0 - d.speed_scale;
  if (ahead.left_clear != ahead.right_clear)
    d.steer_dps = (ahead.left_clear > ahead.right_clear ? 1.0 : -1.0) * p.steer_dps * urgency;
  return d;
}

double turn_allowed(double turn, const ObstacleDecision& d) {
  if ((turn > 0.0 && d.no_turn_left) || (turn < 0.0 && d.no_turn_right)) return 0.0;
  return turn;
}

}  // namespace minder::core::control
