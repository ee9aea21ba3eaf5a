// Fahn & Wang's rules, section 5.3 (Eq. 31–33), as fractions of the frame so that a 320×240
// frame reproduces the paper's pixel thresholds exactly. Pure functions.
#pragma once

#include <minder/core/control/commands.hpp>

namespace minder::core::control {

inline constexpr double kPaperUpFraction = 50.0 / 240.0;      // Eq. 31: up if y ≤ 50 of 240
inline constexpr double kPaperDownFraction = 190.0 / 240.0;   //         down if y ≥ 190
inline constexpr double kPaperLeftFraction = 100.0 / 320.0;   // Eq. 32: left if x ≤ 100 of 320
inline constexpr double kPaperRightFraction = 220.0 / 320.0;  //         right if x ≥ 220
inline constexpr double kPaperBackwardCm = 60.0;              // Eq. 33: backward if D ≤ 60 cm
inline constexpr double kPaperForwardCm = 120.0;              //         forward if D ≥ 120 cm

// Eq. 31: up / down / none from the target centre's y in a frame `height` pixels high.
[[nodiscard]] PtzCommand paper_tilt_rule(double y, int height);
// Eq. 32: left / right / stop (= no-operation) from the centre's x in a frame `width` wide.
[[nodiscard]] WheelCommand paper_turn_rule(double x, int width);
// Eq. 33: backward / forward / stop from the laser distance to the target.
[[nodiscard]] WheelCommand paper_distance_rule(double distance_cm);

}  // namespace minder::core::control
