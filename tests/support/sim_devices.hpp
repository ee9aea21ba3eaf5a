// Every device on its "sim" driver (byte-exact simulators behind ptys), with quick reconnects and
// the PTZ polled every `ptz_poll`: the rig of the control and closed-loop tests, which adjust
// what they test on top.
#pragma once

#include <algorithm>

#include <minder/hardware/devices.hpp>

#include "support/hw_wait.hpp"

namespace minder::test {

inline hw::DevicesConfig all_sim_devices(std::chrono::milliseconds ptz_poll) {
  hw::DevicesConfig c;
  c.ptz = hw::PtzConfig{};
  c.ptz->driver = "sim";
  c.ptz->visca.poll_period = ptz_poll;
  c.laser = hw::LaserConfig{};
  c.laser->driver = "sim";
  c.motors = hw::MotorsConfig{};
  c.motors->driver = "sim";
  c.sonar = hw::SonarConfig{};
  c.sonar->driver = "sim";
  c.link = fast_link();
  return c;
}

// The control loop tests' rig: every device simulated, no motor ramp, and the motor watchdog out
// of the way (the loop's own watchdogs are under test).
inline hw::DevicesConfig control_test_devices() {
  hw::DevicesConfig c = all_sim_devices(std::chrono::milliseconds(20));
  c.motors->motors.max_acceleration = 0.0;
  c.motors->motors.watchdog = std::chrono::seconds(30);
  return c;
}

// All four links connected and the laser has sent a scan.
inline bool ready_for_control(const hw::Devices& d) {
  const auto s = d.link_states();
  return s.size() == 4 &&
         std::all_of(s.begin(), s.end(), [](const hw::LinkState& l) { return l.status == hw::LinkStatus::connected; }) &&
         d.laser()->last_scan.has_value();
}

}  // namespace minder::test
