// Wheel motors behind a Pololu Micro Serial Servo Controller (Pololu or Mini SSC II mode), driving
// continuous-rotation servos or RC motor drivers.
//
// Safety contract: a command watchdog stops both wheels when no set_wheels() arrived within
// `watchdog` (and raises the SafetyHook); stop_wheels(), stop(), a lost or failing link all leave
// the commanded speeds at 0. After a reconnect the current (stopped, unless commanded since) pulses
// are re-sent, because the controller boots with its servos off.
#pragma once

#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include <minder/hardware/codec/servo.hpp>
#include <minder/hardware/driver.hpp>

namespace minder::hw {

struct MotorParams {
  servo::Protocol protocol = servo::Protocol::pololu;
  unsigned left_channel = 0;
  unsigned right_channel = 1;
  servo::WheelCalibration left{};
  servo::WheelCalibration right{1500.0, 200.0, true};  // mirrored side
  double minissc_us_per_step = servo::kMiniSscUsPerStep;
  double max_acceleration = 4.0;                // speed units (full scale = 1) per second; 0 = unlimited
  std::chrono::milliseconds frame_period{20};   // one pulse update per servo per RC frame at most
  std::chrono::milliseconds refresh_period{500};  // unchanged pulses are re-sent this often
  std::chrono::milliseconds watchdog{300};

  bool operator==(const MotorParams&) const = default;
};

struct WheelCommands {
  double target_left = 0.0, target_right = 0.0;  // last requested, in [-1, 1]
  double left = 0.0, right = 0.0;                // after the acceleration ramp (what is being sent)
  double left_pulse_us = 0.0, right_pulse_us = 0.0;
  bool watchdog_tripped = false;                 // stopped by the watchdog since the last command
  std::uint64_t watchdog_trips = 0;
  std::optional<std::chrono::system_clock::time_point> last_command;
};

class MotorDriver : public virtual Driver {
 public:
  // Any thread. Speeds clamped to [-1, 1]; also feeds the watchdog.
  virtual void set_wheels(double left, double right) = 0;
  // Any thread: immediate stop (no ramp).
  virtual void stop_wheels() = 0;
  [[nodiscard]] virtual WheelCommands commands() const = 0;
};

// The robot's time, which the watchdog and the ramp measure.
using MotorClock = std::function<std::chrono::steady_clock::time_point()>;

// `clock` empty = real time. A simulated robot passes its world clock: commands come once per
// simulated frame, however slowly the host runs.
[[nodiscard]] std::shared_ptr<MotorDriver> make_servo_motors(const boost::asio::any_io_executor& executor,
                                                             PortOpener opener, std::string port_label,
                                                             MotorParams params, LinkParams link = {},
                                                             MotorClock clock = {});

}  // namespace minder::hw
