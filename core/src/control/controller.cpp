// The two follow controllers and the geometry they share.
#include <minder/core/control/controller.hpp>
#include <minder/core/control/head_axis.hpp>
#include <minder/core/control/paper_rules.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace minder::core::control {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

double ramp(double current, double wanted, double max_step) {
  return current + std::clamp(wanted - current, -max_step, max_step);
}

WheelCommand wheel_command_of(double speed, double turn_dps) {
  if (std::abs(speed) < 1e-3 && std::abs(turn_dps) < 1e-3) return WheelCommand::stop;
  // Compare in comparable units: 1 full-scale unit of speed ~ 60 °/s of turning.
  if (std::abs(turn_dps) / 60.0 > std::abs(speed)) return turn_dps > 0 ? WheelCommand::left : WheelCommand::right;
  return speed > 0 ? WheelCommand::forward : WheelCommand::backward;
}

// Eq. 31–33 as fixed-speed commands: the paper's rules, nothing more.
class PaperController final : public Controller {
 public:
  explicit PaperController(const ControllerParams& p) : p_(p) {}

  ControlOutput step(const ControlInput& in) override {
    ControlOutput out;
    if (!in.target) return out;
    const TargetView& v = *in.target;
    out.ptz = paper_tilt_rule(v.y, v.height);
    out.tilt_dps = out.ptz == PtzCommand::up ? p_.paper_tilt_dps : out.ptz == PtzCommand::down ? -p_.paper_tilt_dps : 0.0;
    out.wheels = paper_turn_rule(v.x, v.width);
    if (out.wheels == WheelCommand::stop && v.distance_cm) out.wheels = paper_distance_rule(*v.distance_cm);
    switch (out.wheels) {
      case WheelCommand::left: out.left = -p_.paper_turn_speed, out.right = p_.paper_turn_speed; break;
      case WheelCommand::right: out.left = p_.paper_turn_speed, out.right = -p_.paper_turn_speed; break;
      case WheelCommand::forward: out.left = out.right = p_.paper_drive_speed; break;
      case WheelCommand::backward: out.left = out.right = -p_.paper_drive_speed; break;
      case WheelCommand::stop: break;
    }
    return out;
  }
  void reset() override {}

 private:
  ControllerParams p_;
};

class DefaultController final : public Controller {
 public:
  explicit DefaultController(const ControllerParams& p)
      : p_(p),
        pan_params_{p.pan_kp, p.pan_kd, p.dead_band_deg, p.dead_band_exit_deg, p.max_pan_dps, p.target_filter_s},
        tilt_params_{p.tilt_kp, p.tilt_kd, p.dead_band_deg, p.dead_band_exit_deg, p.max_tilt_dps, p.target_filter_s} {}

  ControlOutput step(const ControlInput& in) override {
    const double dt = last_t_ ? std::clamp(in.t - *last_t_, 0.0, 0.5) : 0.0;
    last_t_ = in.t;
    double want_speed = 0.0, want_turn = 0.0, pan = 0.0, tilt = 0.0;
    if (in.target) {
      const TargetView& v = *in.target;
      const double ex = pixel_to_angle_deg(v.x, v.width, p_.hfov_deg);     // + = right of centre
      const double ey = -pixel_to_angle_deg(v.y, v.height, p_.vfov_deg);   // + = above centre
      pan = pan_.step(ex, dt, pan_params_);
      tilt = tilt_.step(ey, dt, tilt_params_);
      const double bearing = -(in.pan_deg + *pan_.filtered());  // target relative to the body, CCW +
      // The body turns to face the target, which brings the pan back to centre. While the head
      // holds still, the body also keeps the target from drifting out of the head's dead band:
      // it turns on the image error when that is the larger. (On the bearing alone, with the pan
      // left off-centre by the last head move, the image error grew past the dead band while the
      // bearing was still inside the body's, and the head moved again, the other way whenever
      // the master had changed sides.)
      const double image_error = -*pan_.filtered();
      const double body_error =
          !pan_.active() && std::abs(image_error) > std::abs(bearing) ? image_error : bearing;
      if (std::abs(body_error) > p_.body_dead_band_deg)
        want_turn = std::clamp(p_.body_kp * body_error, -p_.max_turn_dps, p_.max_turn_dps);
      if (v.distance_cm) {
        const double err = *v.distance_cm - p_.target_distance_cm;
        if (std::abs(err) > p_.distance_dead_band_cm)
          want_speed = std::clamp(p_.speed_gain_per_cm * err, -p_.max_speed, p_.max_speed);
        // Drive mostly when facing the target: no wide arcs into furniture.
        want_speed *= std::max(0.0, std::cos(bearing / kDegPerRad));
      }
    } else {
      pan_.reset(), tilt_.reset();
    }
    speed_ = ramp(speed_, want_speed, p_.max_linear_accel * dt);
    turn_ = ramp(turn_, want_turn, p_.max_angular_accel_dps2 * dt);
    ControlOutput out;
    // Head and body never fight. Inside the head's dead band the head holds still on the body
    // and the body's turn (toward the target) carries the camera, so the pan comes back to centre
    // through the image error it makes. Once the head moves, it also counter-rotates the body's
    // turn, so it keeps the target. (Counter-rotating inside the dead band too held the head
    // still in the world while the target walked on: the PD then pulled against it, and the pan
    // command flipped sign on every episode.)
    const double want_pan =
        in.target && pan_.active() ? std::clamp(pan + turn_, -p_.max_pan_dps, p_.max_pan_dps) : 0.0;
    out.pan_dps = pan_gate_.step(want_pan, in.t, {p_.min_pan_dps, p_.reverse_dwell_s});
    out.tilt_dps = tilt_gate_.step(tilt, in.t, {p_.min_tilt_dps, p_.reverse_dwell_s});
    out.ptz = ptz_command_of(out.pan_dps, out.tilt_dps);
    const WheelSpeeds w = mix_wheels(speed_, turn_, p_);
    out.left = w.left, out.right = w.right;
    out.wheels = wheel_command_of(speed_, turn_);
    return out;
  }
  void reset() override {
    pan_.reset(), tilt_.reset();
    pan_gate_.reset(), tilt_gate_.reset();
    speed_ = turn_ = 0.0;
    last_t_.reset();
  }

 private:
  ControllerParams p_;
  HeadAxisParams pan_params_, tilt_params_;
  HeadAxisPd pan_, tilt_;
  HeadSpeedGate pan_gate_, tilt_gate_;
  double speed_ = 0.0, turn_ = 0.0;
  std::optional<double> last_t_;
};

}  // namespace

PtzCommand ptz_command_of(double pan_dps, double tilt_dps) {
  if (pan_dps == 0.0 && tilt_dps == 0.0) return PtzCommand::none;
  if (std::abs(pan_dps) >= std::abs(tilt_dps)) return pan_dps > 0 ? PtzCommand::right : PtzCommand::left;
  return tilt_dps > 0 ? PtzCommand::up : PtzCommand::down;
}

WheelCommand wheel_command_of_sides(double left, double right) {
  if (left == 0.0 && right == 0.0) return WheelCommand::stop;
  if (left > 0.0 && right > 0.0) return WheelCommand::forward;
  if (left < 0.0 && right < 0.0) return WheelCommand::backward;
  return right > left ? WheelCommand::left : WheelCommand::right;
}

double pixel_to_angle_deg(double v, int size, double fov_deg) {
  const double half = size / 2.0;
  const double focal = half / std::tan(fov_deg / 2.0 / kDegPerRad);
  return std::atan((v - half) / focal) * kDegPerRad;
}

WheelSpeeds mix_wheels(double speed, double turn_dps, const ControllerParams& p) {
  const double diff = (turn_dps / kDegPerRad) * p.wheel_base_m / 2.0 / p.full_scale_mps;
  double s = speed;
  const double peak = std::abs(s) + std::abs(diff);
  if (peak > 1.0) s = std::copysign(std::max(0.0, 1.0 - std::abs(diff)), s);
  const double d = std::clamp(diff, -1.0, 1.0);
  return {std::clamp(s - d, -1.0, 1.0), std::clamp(s + d, -1.0, 1.0)};
}

std::unique_ptr<Controller> make_controller(const ControllerParams& p) {
  if (p.method == "default") return std::make_unique<DefaultController>(p);
  if (p.method == "paper") return std::make_unique<PaperController>(p);
  throw std::invalid_argument("unknown control method: " + p.method);
}

}  // namespace minder::core::control
