// Servo-controller wheel driver. The controller never answers, so "connected" means the port is open;
// the frame ticker does everything: watchdog, acceleration ramp, and (re)sending pulses.
#include <minder/hardware/motors.hpp>

#include <algorithm>
#include <cmath>

#include "link_engine.hpp"

namespace minder::hw {
namespace {

class ServoMotors final : public MotorDriver, public detail::LinkEngine {
 public:
  ServoMotors(const net::any_io_executor& ex, PortOpener opener, std::string port, MotorParams p, LinkParams link,
              MotorClock clock)
      : LinkEngine(ex, std::move(opener), link,
                   detail::link_identity("motors", p.protocol == servo::Protocol::pololu ? "pololu" : "minissc", std::move(port))),
        params_(p),
        clock_(std::move(clock)) {
    cmd_.left_pulse_us = p.left.neutral_us;
    cmd_.right_pulse_us = p.right.neutral_us;
  }

  void set_wheels(double left, double right) override {
    const double l = std::clamp(std::isfinite(left) ? left : 0.0, -1.0, 1.0);
    const double r = std::clamp(std::isfinite(right) ? right : 0.0, -1.0, 1.0);
    post([this, l, r] {
      last_command_ = now();
      publish([&](WheelCommands& c) {
        c.target_left = l;
        c.target_right = r;
        c.watchdog_tripped = false;
        c.last_command = std::chrono::system_clock::now();
      });
    });
  }

  void stop_wheels() override {
    post([this] { halt(); });
  }

  WheelCommands commands() const override {
    std::lock_guard lock(mu_);
    return cmd_;
  }

 private:
  template <class F>
  void publish(F&& f) {
    std::lock_guard lock(mu_);
    f(cmd_);
  }

  void halt() {
    publish([](WheelCommands& c) { c.target_left = c.target_right = c.left = c.right = 0.0; });
    last_command_.reset();
    send_pulses();
  }

  void on_open() override {
    mark_ready();
    if (params_.protocol == servo::Protocol::pololu) {
      // Instant slew: the ramp is ours, so the controller must not add its own.
      send(servo::pololu_set_speed(params_.left_channel, 0));
      send(servo::pololu_set_speed(params_.right_channel, 0));
    }
    send_pulses();
    last_tick_ = now();
    start_ticker(params_.frame_period);
  }

  void on_down() override {
    // The wheels are not driven any more; whatever comes next starts from stopped.
    publish([](WheelCommands& c) { c.target_left = c.target_right = c.left = c.right = 0.0; });
    last_command_.reset();
    update_pulses();
  }

  void on_stop() override { halt(); }

  void on_bytes(ByteView bytes) override {
    // The controller is transmit-only; anything received is noise on the line.
    note_discarded(bytes.size());
  }

  void on_tick() override {
    const auto t = now();
    const double dt = std::chrono::duration<double>(t - last_tick_).count();
    last_tick_ = t;
    if (last_command_ && t - *last_command_ > params_.watchdog) {
      last_command_.reset();
      publish([](WheelCommands& c) {
        c.target_left = c.target_right = c.left = c.right = 0.0;
        c.watchdog_tripped = true;
        ++c.watchdog_trips;
      });
      send_pulses();
      raise_safety("motor command watchdog expired");
      return;
    }
    bool changed = false;
    publish([&](WheelCommands& c) {
      changed = ramp(c.left, c.target_left, dt) | ramp(c.right, c.target_right, dt);
    });
    if (changed || Clock::now() - last_sent_ >= params_.refresh_period) send_pulses();  // link upkeep: real time
  }

  bool ramp(double& current, double target, double dt) const {
    const double before = current;
    if (params_.max_acceleration <= 0.0) {
      current = target;
    } else {
      const double step = params_.max_acceleration * dt;
      current = std::clamp(target, current - step, current + step);
    }
    return current != before;
  }

  [[nodiscard]] Clock::time_point now() const { return clock_ ? clock_() : Clock::now(); }

  void update_pulses() {
    publish([&](WheelCommands& c) {
      c.left_pulse_us = servo::pulse_for_speed(c.left, params_.left);
      c.right_pulse_us = servo::pulse_for_speed(c.right, params_.right);
    });
  }

  void send_pulses() {
    update_pulses();
    const auto c = commands();
    last_sent_ = Clock::now();
    send(servo::position_command(params_.protocol, params_.left_channel, c.left_pulse_us, params_.minissc_us_per_step));
    send(servo::position_command(params_.protocol, params_.right_channel, c.right_pulse_us,
                                 params_.minissc_us_per_step));
  }

  MotorParams params_;
  MotorClock clock_;  // empty = real time
  std::optional<Clock::time_point> last_command_;
  Clock::time_point last_tick_{};
  Clock::time_point last_sent_{};
  mutable std::mutex mu_;
  WheelCommands cmd_;
};

}  // namespace

std::shared_ptr<MotorDriver> make_servo_motors(const boost::asio::any_io_executor& executor, PortOpener opener,
                                               std::string port_label, MotorParams params, LinkParams link,
                                               MotorClock clock) {
  return std::make_shared<ServoMotors>(executor, std::move(opener), std::move(port_label), params, link, std::move(clock));
}

}  // namespace minder::hw
