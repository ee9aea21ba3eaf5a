// Follow controllers: one frame's target view + head position → PTZ and wheel commands.
//
// `paper`: Eq. 31–33 as bang-bang commands at fixed speeds (turning wins over distance).
// `default`: PD pan/tilt on the low-pass filtered target position with a hysteresis dead band
// (no hunting, no constant re-centring), the body turning to bring the pan back to centre and,
// while the head holds still, to keep the target inside the head's dead band (the head still on
// the body inside its dead band, compensating the body's rotation while it moves: head and body
// never fight), head speeds below the
// head's slowest step dropped and a minimum dwell before a head axis reverses (head_axis.hpp),
// forward speed proportional to the distance error outside a dead band, acceleration limits on
// the body's linear and angular speed.
//
// A controller keeps state between frames (derivative, ramps); step() calls must come in
// non-decreasing t. Not thread-safe: one owner.
#pragma once

#include <memory>
#include <string>

#include <minder/core/control/commands.hpp>

namespace minder::core::control {

struct ControllerParams {
  std::string method = "default";   // "default" | "paper"
  double hfov_deg = 48.8;           // EVI-D30 at the wide end
  double vfov_deg = 37.6;
  double max_pan_dps = 60.0, max_tilt_dps = 30.0;
  // default controller
  double pan_kp = 2.5, pan_kd = 0.15;     // °/s per ° of error, °/s per °/s
  double tilt_kp = 2.0, tilt_kd = 0.1;
  // The head leaves the target alone while it is within 12° of the image centre (half the
  // half-width: the face stays well in view) and the body turns toward it; a narrower band
  // has the head out and back on every step of a walking master.
  double dead_band_deg = 6.0;             // inside: the head holds still
  double dead_band_exit_deg = 12.0;       // outside: the head starts moving (hysteresis)
  double target_filter_s = 0.15;          // low-pass on the target's angles (detector box jitter)
  double min_pan_dps = 3.3, min_tilt_dps = 2.5;  // the head's slowest step (EVI-D30): slower = still
  double reverse_dwell_s = 0.5;           // a head direction is held this long before it may reverse
  // The body turn rate (°/s) per ° of target bearing, or of image offset while the head holds
  // still (the larger). With 3 and 3° the body keeps a walking master inside the head's dead
  // band, so the head moves less and reverses less (minder-eval follow; docs/control.md).
  double body_kp = 3.0;
  double body_dead_band_deg = 3.0;
  double max_turn_dps = 60.0;
  double target_distance_cm = 90.0;       // the middle of Fahn & Wang's 60–120 cm band
  double distance_dead_band_cm = 12.0;
  double speed_gain_per_cm = 0.03;        // forward speed (full scale) per cm of error (chosen with minder-eval follow)
  double max_speed = 1.0;                 // full scale: the master walks at 0.45 m/s
  double max_linear_accel = 1.5;          // full scale per second
  double max_angular_accel_dps2 = 180.0;
  double wheel_base_m = 0.34;
  double full_scale_mps = 0.6;            // wheel speed 1.0 in m/s (calibration of the motors)
  // paper controller
  double paper_tilt_dps = 15.0;
  double paper_turn_speed = 0.3;
  double paper_drive_speed = 0.5;

  bool operator==(const ControllerParams&) const = default;
};

class Controller {
 public:
  virtual ~Controller() = default;
  [[nodiscard]] virtual ControlOutput step(const ControlInput& in) = 0;
  virtual void reset() = 0;  // forget derivative and ramp state (after a stop)
};

// Throws std::invalid_argument for an unknown method.
[[nodiscard]] std::unique_ptr<Controller> make_controller(const ControllerParams& p);

// Angular offset (degrees) of pixel coordinate `v` from the centre of an axis `size` pixels long
// whose field of view is `fov_deg` (pinhole).
[[nodiscard]] double pixel_to_angle_deg(double v, int size, double fov_deg);

// Differential-drive mixing: linear speed (full scale) and turn rate (°/s, CCW +) → (left, right)
// wheel speeds in full scale, clamped to [-1, 1] preserving the turn.
struct WheelSpeeds {
  double left = 0.0, right = 0.0;
};
[[nodiscard]] WheelSpeeds mix_wheels(double speed, double turn_dps, const ControllerParams& p);

}  // namespace minder::core::control
