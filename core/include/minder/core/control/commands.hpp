// Value types of the follow controllers: what a controller sees of the target on one frame and
// the commands it answers with. Plain structs, no threading concerns.
//
// Conventions: image coordinates in pixels of the frame (top-left origin); pan + = right,
// tilt + = up (as hw::PtzDriver::drive); wheel speeds are fractions of full scale in [-1, 1];
// a bearing is degrees relative to the robot's heading, CCW positive (as the sonar map).
#pragma once

#include <optional>

namespace minder::core::control {

// Fahn & Wang's command set (Eq. 30), plus `none` for the PTZ's "no-operation".
enum class PtzCommand { none, up, down, left, right };
enum class WheelCommand { stop, forward, backward, left, right };

[[nodiscard]] const char* to_string(PtzCommand c);
[[nodiscard]] const char* to_string(WheelCommand c);

// The command a pair of speeds amounts to, for reporting. PTZ: the faster axis' direction
// (pan + = right, tilt + = up), none when both are 0. Wheels: stop when both are 0, forward or
// backward when both turn that way, otherwise the turn (left when the right wheel is faster).
[[nodiscard]] PtzCommand ptz_command_of(double pan_dps, double tilt_dps);
[[nodiscard]] WheelCommand wheel_command_of_sides(double left, double right);

// The followed target in one frame.
struct TargetView {
  double x = 0.0, y = 0.0;            // centre of the target's window, pixels
  int width = 320, height = 240;      // frame size
  std::optional<double> distance_cm;  // laser range at the target's bearing, when known
};

struct ControlInput {
  double t = 0.0;                     // seconds on the frame clock
  std::optional<TargetView> target;   // nullopt: nothing to follow on this frame
  double pan_deg = 0.0, tilt_deg = 0.0;  // head position as last reported
};

struct ControlOutput {
  PtzCommand ptz = PtzCommand::none;
  double pan_dps = 0.0, tilt_dps = 0.0;
  WheelCommand wheels = WheelCommand::stop;
  double left = 0.0, right = 0.0;
};

}  // namespace minder::core::control
