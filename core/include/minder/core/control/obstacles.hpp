// Obstacle avoidance over paper 2's sonar local map: 32 sectors of 11.25°, sector k centred on
// bearing k·11.25° (0 ahead, CCW), nearest range per sector. Pure function of the map and the
// wanted motion: slow down as obstacles ahead get closer, steer toward the freer side, stop
// forward motion when the way ahead is blocked (turning on the spot and reversing stay allowed).
#pragma once

#include <array>
#include <cstddef>
#include <optional>

namespace minder::core::control {

inline constexpr std::size_t kObstacleSectors = 32;
using SectorMap = std::array<std::optional<double>, kObstacleSectors>;  // metres, nullopt = free

struct ObstacleParams {
  double stop_m = 0.35;          // nearest obstacle ahead below this: no forward motion
  double slow_m = 0.9;           // below this: forward speed scaled down linearly to stop_m
  double cone_half_deg = 35.0;   // "ahead" = sectors whose centre lies within this of 0°
  double steer_dps = 30.0;       // turn rate added toward the freer side at stop_m
  double ignore_bearing_deg = 12.0;  // obstacles this close to the target's bearing are the target

  bool operator==(const ObstacleParams&) const = default;
};

struct ObstacleDecision {
  double speed_scale = 1.0;      // multiply forward speed by this (0 = blocked)
  double steer_dps = 0.0;        // add to the turn rate (CCW +)
  bool blocked = false;
  std::optional<std::size_t> sector;  // nearest obstacle ahead, if any
  std::optional<double> range_m;
};

// `target_bearing_deg`: the followed person (not an obstacle to steer around), when known.
[[nodiscard]] ObstacleDecision assess_obstacles(const SectorMap& sectors,
                                                std::optional<double> target_bearing_deg,
                                                const ObstacleParams& p = {});

}  // namespace minder::core::control
