// hw::Devices with every device on its "sim" driver: the facade's getters and commands, and the
// safety contract — shutdown, watchdog expiry, a driver error and a lost link each end with the
// wheels stopped and the PTZ drive stopped, as seen by the simulated devices themselves.
#include <gtest/gtest.h>

#include <cmath>

#include <minder/hardware/devices.hpp>
#include <minder/hardware/sim/laser_devices.hpp>
#include <minder/hardware/sim/rflex_device.hpp>
#include <minder/hardware/sim/servo_device.hpp>
#include <minder/hardware/sim/visca_device.hpp>

#include "support/hw_wait.hpp"

namespace minder::hw {
namespace {

using test::eventually;

DevicesConfig all_sim(std::chrono::milliseconds watchdog = std::chrono::seconds(30)) {
  DevicesConfig c;
  c.ptz = PtzConfig{};
  c.ptz->driver = "sim";
  c.ptz->visca.poll_period = std::chrono::milliseconds(20);
  c.laser = LaserConfig{};
  c.laser->driver = "sim";
  c.laser->scip2.scan_timeout = std::chrono::milliseconds(300);
  c.motors = MotorsConfig{};
  c.motors->driver = "sim";
  c.motors->motors.max_acceleration = 0.0;
  c.motors->motors.watchdog = watchdog;
  c.sonar = SonarConfig{};
  c.sonar->driver = "sim";
  c.link.backoff_initial = std::chrono::milliseconds(10);
  c.link.backoff_max = std::chrono::milliseconds(100);
  return c;
}

struct Robot {
  explicit Robot(DevicesConfig c) : devices(std::move(c)) { devices.start(io.executor()); }
  ~Robot() { devices.stop(); }

  bool all_connected() const {
    const auto states = devices.link_states();
    return states.size() == 4 && std::all_of(states.begin(), states.end(), [](const LinkState& s) {
             return s.status == LinkStatus::connected;
           });
  }
  sim::HeadState head() {
    return devices.ptz_simulator()->with([](sim::ViscaDevice& d) { return d.state(); });
  }
  double wheel(unsigned ch) {
    const auto& cal = ch == 0 ? MotorParams{}.left : MotorParams{}.right;
    return devices.servo_simulator()->with([&](sim::ServoDevice& d) { return d.state().wheel_speed(ch, cal); });
  }
  bool wheels_stopped() {
    return devices.servo_simulator()->with([](sim::ServoDevice& d) {
      const auto& ch = d.state().channels;
      return ch[0].pulse_us && ch[1].pulse_us && *ch[0].pulse_us == 1500.0 && *ch[1].pulse_us == 1500.0;
    });
  }
  // Wheels turning and the head panning, as the devices see it.
  void get_moving() {
    devices.set_wheels(0.6, 0.6);
    devices.ptz_drive(25.0, 0.0);
    ASSERT_TRUE(eventually([&] { return std::abs(wheel(0) - 0.6) < 0.01 && head().pan_dps > 0.0; }));
  }

  test::IoThread io;
  Devices devices;
};

TEST(Devices, AllSimDevicesConnectAndAnswer) {
  Robot r(all_sim());
  ASSERT_TRUE(eventually([&] { return r.all_connected(); }));
  EXPECT_EQ(r.devices.names(), (std::vector<std::string>{"ptz", "laser", "motors", "sonar"}));
  EXPECT_EQ(r.devices.link_state("laser")->driver, "scip2");
  EXPECT_FALSE(r.devices.link_state("camera"));

  r.devices.ptz_move_to(12.0, 3.0);
  r.devices.ptz_zoom(0.25);
  ASSERT_TRUE(eventually([&] {
    const auto p = r.devices.ptz();
    return p->pan_deg && std::abs(*p->pan_deg - 12.0) < 0.2 && p->zoom && std::abs(*p->zoom - 0.25) < 0.01;
  }));

  r.devices.set_target_bearing(5.0);
  ASSERT_TRUE(eventually([&] { return r.devices.laser()->target_distance_m.has_value(); }));
  const auto laser = *r.devices.laser();
  EXPECT_NEAR(*laser.target_distance_m, 3.0, 1e-3);  // the simulator's default wall
  EXPECT_EQ(laser.last_scan->count, 682U);
  EXPECT_NEAR(*r.devices.target_distance(-30.0), 3.0, 1e-3);
  ASSERT_TRUE(r.devices.laser_scan());

  r.devices.set_wheels(0.3, -0.3);
  ASSERT_TRUE(eventually([&] { return std::abs(r.wheel(0) - 0.3) < 0.01 && std::abs(r.wheel(1) + 0.3) < 0.01; }));
  EXPECT_DOUBLE_EQ(r.devices.wheels()->target_left, 0.3);

  ASSERT_TRUE(eventually([&] { return r.devices.sonar().has_value(); }));
  EXPECT_NEAR(*r.devices.sonar()->nearest_m[0], 2.5, 1e-3);
  EXPECT_EQ(r.devices.safety().safe_stops, 0U);
}

TEST(Devices, ShutdownStopsWheelsAndPtzDrive) {
  Robot r(all_sim());
  ASSERT_TRUE(eventually([&] { return r.all_connected(); }));
  r.get_moving();
  r.devices.stop();
  ASSERT_TRUE(eventually([&] { return r.wheels_stopped() && r.head().pan_dps == 0.0; }));
  EXPECT_EQ(r.devices.safety().last_reason, "shutdown");
  for (const auto& s : r.devices.link_states()) EXPECT_EQ(s.status, LinkStatus::disconnected) << s.name;
}

TEST(Devices, WatchdogExpiryStopsWheelsAndPtzDrive) {
  Robot r(all_sim(std::chrono::milliseconds(300)));
  ASSERT_TRUE(eventually([&] { return r.all_connected(); }));
  r.get_moving();
  // No fresh wheel command: the watchdog trips and the whole robot goes to its safe state.
  ASSERT_TRUE(eventually([&] { return r.wheels_stopped() && r.head().pan_dps == 0.0; }));
  EXPECT_EQ(r.devices.safety().last_reason, "motor command watchdog expired");
  EXPECT_TRUE(r.devices.wheels()->watchdog_tripped);
  EXPECT_GE(r.devices.safety().stops_by_reason.at("motor command watchdog expired"), 1U);
}

TEST(Devices, LostLinkStopsWheelsAndPtzDrive) {
  Robot r(all_sim());
  ASSERT_TRUE(eventually([&] { return r.all_connected(); }));
  r.get_moving();
  r.devices.rflex_simulator()->unplug();
  ASSERT_TRUE(eventually([&] { return r.wheels_stopped() && r.head().pan_dps == 0.0; }));
  EXPECT_EQ(r.devices.safety().last_reason.rfind("sonar link lost", 0), 0U) << r.devices.safety().last_reason;
  EXPECT_EQ(r.devices.link_state("sonar")->status, LinkStatus::reconnecting);
  r.devices.rflex_simulator()->replug();
  ASSERT_TRUE(eventually([&] { return r.all_connected(); }));
  // Commands flow again once the operator (control loop) commands again.
  r.get_moving();
}

TEST(Devices, DriverErrorStopsWheelsAndPtzDrive) {
  Robot r(all_sim());
  ASSERT_TRUE(eventually([&] { return r.all_connected(); }));
  r.get_moving();
  r.devices.scip2_simulator()->set_muted(true);  // the laser hangs: no more scans
  ASSERT_TRUE(eventually([&] { return r.devices.link_state("laser")->status == LinkStatus::error; }));
  ASSERT_TRUE(eventually([&] { return r.wheels_stopped() && r.head().pan_dps == 0.0; }));
  // Streaming, the silence reads as "laser stopped sending scans"; a link that was restarting
  // when the laser went quiet (a slow run) reports the unanswered start-up command instead.
  EXPECT_EQ(r.devices.safety().last_reason.rfind("laser link lost: ", 0), 0U) << r.devices.safety().last_reason;
}

TEST(Devices, AbsentDevicesAreAbsentAndUnknownDriversRefused) {
  DevicesConfig c;
  c.motors = MotorsConfig{};
  c.motors->driver = "sim";
  Robot r(c);
  EXPECT_EQ(r.devices.names(), std::vector<std::string>{"motors"});
  EXPECT_FALSE(r.devices.ptz());
  EXPECT_FALSE(r.devices.laser());
  EXPECT_FALSE(r.devices.sonar());
  EXPECT_FALSE(r.devices.target_distance(0.0));
  EXPECT_EQ(r.devices.ptz_simulator(), nullptr);
  r.devices.ptz_drive(10.0, 0.0);  // ignored, no crash

  DevicesConfig bad;
  bad.laser = LaserConfig{};
  bad.laser->driver = "urg";
  EXPECT_THROW(Devices{bad}, std::invalid_argument);
}

}  // namespace
}  // namespace minder::hw
