// A laser world with one person standing still: two leg cylinders (radius 6 cm, 0.18 m apart
// across the line of sight) at kStandingPerson in the laser's frame, and a wall 4 m ahead over
// ±60°. The range hook of the SCIP 2.0 and LMS200 device simulators (bearing in degrees).
#pragma once

#include <minder/eval/people/simulated_people.hpp>

#include <cmath>
#include <numbers>
#include <optional>
#include <vector>

namespace minder::test {

inline const Eigen::Vector2d kStandingPerson{2.0, 0.3};

inline std::optional<double> standing_person_world(double bearing_deg) {
  const std::vector<core::people::Cylinder> legs{{kStandingPerson + Eigen::Vector2d(0.0, 0.09), 0.06},
                                                 {kStandingPerson - Eigen::Vector2d(0.0, 0.09), 0.06}};
  if (const auto r = core::people::range_to(legs, bearing_deg * std::numbers::pi / 180.0)) return *r;
  if (std::abs(bearing_deg) > 60.0) return std::nullopt;
  return 4.0 / std::cos(bearing_deg * std::numbers::pi / 180.0);
}

}  // namespace minder::test
