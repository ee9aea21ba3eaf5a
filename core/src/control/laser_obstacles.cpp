#include <minder/core/control/laser_obstacles.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace minder::core::control {
namespace {

constexpr double kRad = std::numbers::pi / 180.0;

double distance_m(const PolarPoint& a, const PolarPoint& b) {
  const double c = std::cos((a.bearing_deg - b.bearing_deg) * kRad);
  return std::sqrt(std::max(0.0, a.range_m * a.range_m + b.range_m * b.range_m - 2.0 * a.range_m * b.range_m * c));
}

void keep_nearest(std::optional<double>& slot, double range_m) {
  if (!slot || range_m < *slot) slot = range_m;
}

}  // namespace

SectorMap echo_sectors(const std::vector<PolarPoint>& echoes, const std::optional<PolarPoint>& followed,
                       const LaserObstacleParams& p) {
  SectorMap map{};
  for (const auto& e : echoes) {
    if (!(e.range_m >= 0.0) || !std::isfinite(e.bearing_deg)) continue;  // not an echo: says nothing
    if (followed && distance_m(e, *followed) <= p.legs_radius_m) continue;
    keep_nearest(map[sector_of_bearing(e.bearing_deg)], e.range_m);
  }
  return map;
}

SectorMap with_bodies(SectorMap map, const std::vector<PolarPoint>& people, const LaserObstacleParams& p) {
  for (const auto& person : people) {
    if (!std::isfinite(person.range_m) || !std::isfinite(person.bearing_deg)) continue;
    // A body the laser is inside of (or touching) spans the whole half plane toward it.
    const double half_deg = person.range_m > p.body_radius_m ? std::asin(p.body_radius_m / person.range_m) / kRad : 90.0;
    const double near_m = std::max(0.0, person.range_m - p.body_radius_m);
    keep_nearest(map[sector_of_bearing(person.bearing_deg)], near_m);  // a far body narrower than a sector
    for (std::size_t k = 0; k < kObstacleSectors; ++k)
      if (bearing_gap_deg(sector_bearing_deg(k), person.bearing_deg) <= half_deg) keep_nearest(map[k], near_m);
  }
  return map;
}

std::optional<std::size_t> person_at_bearing(const std::vector<PolarPoint>& people, double target_bearing_deg,
                                             const LaserObstacleParams& p) {
  std::optional<std::size_t> best;
  double best_gap = p.target_gate_deg;
  for (std::size_t i = 0; i < people.size(); ++i) {
    const double gap = bearing_gap_deg(people[i].bearing_deg, target_bearing_deg);
    if (gap <= best_gap) best = i, best_gap = gap;
  }
  return best;
}

ObstacleDecision assess_laser_obstacles(const LaserObstacleView& view, double max_age_s, const ObstacleParams& p) {
  if (!(view.age_s <= max_age_s)) {
    ObstacleDecision stale;
    stale.blocked = true;
    stale.speed_scale = 0.0;
    return stale;
  }
  return assess_obstacles(view.sectors, std::nullopt, p);
}

ObstacleDecision most_cautious(const ObstacleDecision& a, const ObstacleDecision& b) {
  ObstacleDecision d = a.speed_scale <= b.speed_scale ? a : b;
  d.blocked = a.blocked || b.blocked;
  d.reverse_scale = std::min(a.reverse_scale, b.reverse_scale);
  d.no_turn_left = a.no_turn_left || b.no_turn_left, d.no_turn_right = a.no_turn_right || b.no_turn_right;
  // The nearer obstacle decides the steer and is the one reported.
  const ObstacleDecision* nearer = !a.range_m ? &b : !b.range_m ? &a : *a.range_m <= *b.range_m ? &a : &b;
  d.steer_dps = nearer->steer_dps, d.sector = nearer->sector, d.range_m = nearer->range_m;
  return d;
}

}  // namespace minder::core::control
