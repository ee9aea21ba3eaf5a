#include <minder/core/control/paper_rules.hpp>

namespace minder::core::control {

const char* to_string(PtzCommand c) {
  switch (c) {
    case PtzCommand::none: return "none";
    case PtzCommand::up: return "up";
    case PtzCommand::down: return "down";
    case PtzCommand::left: return "left";
    case PtzCommand::right: return "right";
  }
  return "none";
}

const char* to_string(WheelCommand c) {
  switch (c) {
    case WheelCommand::stop: return "stop";
    case WheelCommand::forward: return "forward";
    case WheelCommand::backward: return "backward";
    case WheelCommand::left: return "left";
    case WheelCommand::right: return "right";
  }
  return "stop";
}

// Thresholds are compared in the paper's 320×240 pixel units after scaling, so the boundary
// pixels (50, 190, 100, 220) fall on the inclusive side exactly, with no rounding drift.
PtzCommand paper_tilt_rule(double y, int height) {
  const double y240 = y * 240.0 / height;
  if (y240 <= kPaperUpFraction * 240.0) return PtzCommand::up;
  if (y240 >= kPaperDownFraction * 240.0) return PtzCommand::down;
  return PtzCommand::none;
}

WheelCommand paper_turn_rule(double x, int width) {
  const double x320 = x * 320.0 / width;
  if (x320 <= kPaperLeftFraction * 320.0) return WheelCommand::left;
  if (x320 >= kPaperRightFraction * 320.0) return WheelCommand::right;
  return WheelCommand::stop;
}

WheelCommand paper_distance_rule(double distance_cm) {
  if (distance_cm <= kPaperBackwardCm) return WheelCommand::backward;
  if (distance_cm >= kPaperForwardCm) return WheelCommand::forward;
  return WheelCommand::stop;
}

}  // namespace minder::core::control
