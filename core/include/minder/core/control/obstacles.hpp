// Obstacle avoidance over the multimodal paper's sonar local map: 32 sectors of 11.25°, sector k
// centred on bearing k·11.25° (0 ahead, CCW), nearest range per sector. Pure function of the map
// and the wanted motion: slow down as obstacles ahead get closer, steer toward the freer side,
// stop forward motion when the way ahead is blocked, and the same for backing up with what is
// behind (turning on the spot stays allowed). Ranges are from the body's edge, bearings from its centre
// (the sensors' geometry on the robot).
#pragma once

#include <array>
#include <cstddef>
#include <optional>

namespace minder::core::control {

inline constexpr std::size_t kObstacleSectors = 32;
using SectorMap = std::array<std::optional<double>, kObstacleSectors>;  // metres, nullopt = free

// Sector k's centre bearing, in (-180, 180]; the sector a bearing falls in; |a - b| in [0, 180].
[[nodiscard]] double sector_bearing_deg(std::size_t k);
[[nodiscard]] std::size_t sector_of_bearing(double bearing_deg);
[[nodiscard]] double bearing_gap_deg(double a_deg, double b_deg);

struct ObstacleParams {
  double stop_m = 0.35;          // nearest obstacle ahead below this: no forward motion
  double slow_m = 0.9;           // below this: forward speed scaled down linearly to stop_m
  double cone_half_deg = 35.0;   // "ahead" = sectors whose centre lies within this of 0°
  double steer_dps = 30.0;       // turn rate added toward the freer side at stop_m
  double ignore_bearing_deg = 12.0;  // obstacles this close to the target's bearing are the target
  // Beside the body, outside the cone: an obstacle closer than beside_stop_m within beside_half_deg
  // of the direction of travel. In the body's path (anywhere in its sector, less than
  // body_half_m + pass_clear_m off the line of travel) it is in the way; clear of it, the body may
  // drive on past it but not turn toward it (a corner would sweep into it).
  double beside_stop_m = 0.2;
  double beside_half_deg = 80.0;
  double body_half_m = 0.2;      // half the body's width
  double pass_clear_m = 0.05;    // the least room left driving past something beside the body

  bool operator==(const ObstacleParams&) const = default;
};

struct ObstacleDecision {
  double speed_scale = 1.0;      // multiply forward speed by this (0 = blocked)
  double steer_dps = 0.0;        // add to the turn rate (CCW +)
  double reverse_scale = 1.0;    // multiply backward speed by this (the same rules behind the robot)
  bool blocked = false;
  // Something right beside the body on that side: driving forward, the body does not turn toward it.
  bool no_turn_left = false, no_turn_right = false;
  std::optional<std::size_t> sector;  // nearest obstacle ahead, if any
  std::optional<double> range_m;
};

// `target_bearing_deg`: the followed person (not an obstacle to steer around), when known.
[[nodiscard]] ObstacleDecision assess_obstacles(const SectorMap& sectors,
                                                std::optional<double> target_bearing_deg,
                                                const ObstacleParams& p = {});

// A forward drive's turn (half the right wheel's speed less the left's: CCW +) without a turn
// toward a side `d` refuses.
[[nodiscard]] double turn_allowed(double turn, const ObstacleDecision& d);

}  // namespace minder::core::control
