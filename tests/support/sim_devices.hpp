// Every device on its "sim" driver (byte-exact simulators behind ptys), with quick reconnects and
// the PTZ polled every `ptz_poll`: the rig of the control and closed-loop tests, which adjust
// what they test on top.
#pragma once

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

}  // namespace minder::test
