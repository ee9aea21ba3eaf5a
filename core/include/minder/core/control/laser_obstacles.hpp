// The laser's view as an obstacle source for assess_obstacles: the scan's nearest echo per sector
// (walls, furniture, anyone's legs) with the followed person's legs left out, and every other
// tracked person's body around its track. The map has the sonar's layout (SectorMap: 32 sectors of
// 11.25°, sector k centred on bearing k·11.25°, 0 ahead, CCW; ranges in metres as the laser
// measures them), so one rule set decides on both. Pure functions over value types; thread-safe.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include <minder/core/control/obstacles.hpp>

namespace minder::core::control {

// A point seen by the laser: bearing (0 ahead, CCW +, degrees) and range (metres).
struct PolarPoint {
  double bearing_deg = 0.0;
  double range_m = 0.0;
};

struct LaserObstacleParams {
  double body_radius_m = 0.25;    // a tracked person's body around the track (legs, arms, a swing)
  double legs_radius_m = 0.45;    // echoes this close to the followed person's track are its legs
  double target_gate_deg = 12.0;  // a target known by bearing only: the tracked person this close

  bool operator==(const LaserObstacleParams&) const = default;
};

// The nearest echo per sector. Echoes within legs_radius_m of `followed` (its track) are left out:
// the followed person is the goal, not an obstacle.
[[nodiscard]] SectorMap echo_sectors(const std::vector<PolarPoint>& echoes, const std::optional<PolarPoint>& followed,
                                     const LaserObstacleParams& p = {});

// `map` with each person's body added: the body's near surface (track range less body_radius_m)
// in the sector of its bearing and in every sector whose centre its body spans.
[[nodiscard]] SectorMap with_bodies(SectorMap map, const std::vector<PolarPoint>& people,
                                    const LaserObstacleParams& p = {});

// Which of `people` is the target seen at `target_bearing_deg` (a followed face): the one nearest
// that bearing, within target_gate_deg; nullopt when nobody is.
[[nodiscard]] std::optional<std::size_t> person_at_bearing(const std::vector<PolarPoint>& people,
                                                           double target_bearing_deg, const LaserObstacleParams& p = {});

// The laser's obstacle map and how old its scan is (seconds, on the control loop's clock).
struct LaserObstacleView {
  SectorMap sectors{};
  double age_s = 0.0;
};

// assess_obstacles over the laser's map (the followed person is already out of it). A view older
// than `max_age_s` blocks forward motion: stale data is not free space.
[[nodiscard]] ObstacleDecision assess_laser_obstacles(const LaserObstacleView& view, double max_age_s,
                                                      const ObstacleParams& p = {});

// The more cautious of two decisions: the lower speed, the steer of the nearer obstacle, blocked
// when either is, no turn toward a side either refuses.
[[nodiscard]] ObstacleDecision most_cautious(const ObstacleDecision& a, const ObstacleDecision& b);

}  // namespace minder::core::control
