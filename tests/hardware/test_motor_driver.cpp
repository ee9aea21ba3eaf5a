// The servo-controller wheel driver against the recording controller simulator, through real ptys.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <memory>
#include <thread>

#include <minder/hardware/motors.hpp>
#include <minder/hardware/serial_byte_port.hpp>
#include <minder/hardware/sim/servo_device.hpp>

#include "support/hw_wait.hpp"

namespace minder::hw {
namespace {

using test::eventually;

const LinkParams kFastLink = test::fast_link();

struct Rig {
  explicit Rig(MotorParams p, MotorClock clock = {}) : params(p), sim({p.protocol, p.minissc_us_per_step}) {
    motors = make_servo_motors(io.executor(), serial_port_opener(sim.path(), 9600), sim.path(), p, kFastLink, std::move(clock));
    motors->set_safety_hook([this](const std::string& what) {
      std::lock_guard lock(mu);
      safety.push_back(what);
    });
    motors->start();
  }
  ~Rig() { motors->stop().wait(); }
  std::optional<double> pulse(unsigned ch) {
    return sim.with([ch](sim::ServoDevice& d) { return d.state().channels[ch].pulse_us; });
  }
  bool pulses_near(double left_us, double right_us) {
    const auto l = pulse(params.left_channel), r = pulse(params.right_channel);
    return l && r && std::abs(*l - left_us) < 0.6 && std::abs(*r - right_us) < 0.6;
  }
  std::vector<std::string> hooks() {
    std::lock_guard lock(mu);
    return safety;
  }

  MotorParams params;
  test::IoThread io;
  sim::ServoSim sim;
  std::shared_ptr<MotorDriver> motors;
  std::mutex mu;
  std::vector<std::string> safety;
};

MotorParams pololu() {
  MotorParams p;
  p.left_channel = 2;
  p.right_channel = 5;
  p.left = {1490.0, 200.0, false};
  p.right = {1510.0, 400.0, true};
  p.max_acceleration = 0.0;
  p.watchdog = std::chrono::milliseconds(300);
  return p;
}

TEST(ServoMotors, PololuPulsesFollowCalibration) {
  Rig rig(pololu());
  ASSERT_TRUE(eventually([&] { return rig.pulses_near(1490.0, 1510.0); }));  // neutral right after connect
  rig.motors->set_wheels(0.5, 0.5);
  ASSERT_TRUE(eventually([&] { return rig.pulses_near(1590.0, 1310.0); }));  // right wheel mirrored
  const auto c = rig.motors->commands();
  EXPECT_DOUBLE_EQ(c.left, 0.5);
  EXPECT_DOUBLE_EQ(c.right_pulse_us, 1310.0);
  EXPECT_NEAR(rig.sim.with([&](sim::ServoDevice& d) { return d.state().wheel_speed(5, rig.params.right); }), 0.5, 1e-3);
}

TEST(ServoMotors, MiniSscModeDrivesTheSameWheels) {
  auto p = pololu();
  p.protocol = servo::Protocol::minissc;
  Rig rig(p);
  rig.motors->set_wheels(-1.0, 0.25);
  // Mini SSC II resolution is one position step (≈3.9 µs).
  ASSERT_TRUE(eventually([&] {
    const auto l = rig.pulse(2), r = rig.pulse(5);
    return l && r && std::abs(*l - 1290.0) < 2.0 && std::abs(*r - 1410.0) < 2.0;
  }));
}

TEST(ServoMotors, AccelerationLimitRampsTheSpeed) {
  auto p = pololu();
  p.max_acceleration = 2.0;  // full speed after 0.5 s
  p.watchdog = std::chrono::seconds(5);
  Rig rig(p);
  rig.motors->set_wheels(1.0, 1.0);
  // Intermediate speeds are observed on the way up: the ramp, not a jump.
  ASSERT_TRUE(eventually([&] {
    const double v = rig.motors->commands().left;
    return v > 0.1 && v < 0.9;
  }));
  ASSERT_TRUE(eventually([&] { return rig.motors->commands().left == 1.0; }));
  ASSERT_TRUE(eventually([&] { return rig.pulses_near(1690.0, 1110.0); }));
}

TEST(ServoMotors, WatchdogStopsTheWheelsWithoutFreshCommands) {
  Rig rig(pololu());
  rig.motors->set_wheels(0.8, 0.8);
  ASSERT_TRUE(eventually([&] { return rig.pulses_near(1650.0, 1190.0); }));
  // No further commands: within the watchdog time the wheels are back at neutral.
  ASSERT_TRUE(eventually([&] { return rig.pulses_near(1490.0, 1510.0); }));
  const auto c = rig.motors->commands();
  EXPECT_TRUE(c.watchdog_tripped);
  EXPECT_EQ(c.watchdog_trips, 1U);
  EXPECT_EQ(c.target_left, 0.0);
  ASSERT_EQ(rig.hooks().size(), 1U);
  EXPECT_EQ(rig.hooks()[0], "motor command watchdog expired");
  // A fresh command runs again.
  rig.motors->set_wheels(-0.5, 0.0);
  ASSERT_TRUE(eventually([&] { return rig.pulses_near(1390.0, 1510.0); }));
  EXPECT_FALSE(rig.motors->commands().watchdog_tripped);
}

TEST(ServoMotors, WatchdogRunsOnTheRobotsClock) {
  // A simulated robot's time stands still while the host is busy rendering and perceiving: wall
  // time alone must not trip the watchdog, the robot's time must.
  auto sim_now = std::make_shared<std::atomic<std::chrono::steady_clock::rep>>(0);
  auto p = pololu();
  Rig rig(p, [sim_now] { return std::chrono::steady_clock::time_point(std::chrono::steady_clock::duration(sim_now->load())); });
  rig.motors->set_wheels(0.8, 0.8);
  ASSERT_TRUE(eventually([&] { return rig.pulses_near(1650.0, 1190.0); }));
  std::this_thread::sleep_for(3 * p.watchdog);  // wall time well past the watchdog
  EXPECT_TRUE(rig.pulses_near(1650.0, 1190.0));
  EXPECT_FALSE(rig.motors->commands().watchdog_tripped);
  EXPECT_TRUE(rig.hooks().empty());
  sim_now->fetch_add(std::chrono::duration_cast<std::chrono::steady_clock::duration>(p.watchdog + std::chrono::milliseconds(50)).count());
  ASSERT_TRUE(eventually([&] { return rig.pulses_near(1490.0, 1510.0); }));
  EXPECT_TRUE(rig.motors->commands().watchdog_tripped);
  ASSERT_EQ(rig.hooks().size(), 1U);
  EXPECT_EQ(rig.hooks()[0], "motor command watchdog expired");
}

TEST(ServoMotors, ReplugPowerCyclesTheControllerAndPulsesAreResent) {
  auto p = pololu();
  p.watchdog = std::chrono::seconds(30);
  Rig rig(p);
  rig.motors->set_wheels(0.5, 0.5);
  ASSERT_TRUE(eventually([&] { return rig.pulses_near(1590.0, 1310.0); }));
  rig.sim.unplug();
  ASSERT_TRUE(eventually([&] { return rig.motors->link_state().status == LinkStatus::reconnecting; }));
  // The lost link stopped the wheels and said so.
  EXPECT_EQ(rig.motors->commands().left, 0.0);
  EXPECT_FALSE(rig.hooks().empty());
  rig.sim.replug();
  EXPECT_FALSE(rig.pulse(2));  // the controller came back with its servos off
  ASSERT_TRUE(eventually([&] { return rig.motors->link_state().status == LinkStatus::connected; }));
  // Re-sent on reconnect: stopped (neutral), not the pre-loss speed.
  ASSERT_TRUE(eventually([&] { return rig.pulses_near(1490.0, 1510.0); }));
  rig.motors->set_wheels(0.5, 0.5);
  ASSERT_TRUE(eventually([&] { return rig.pulses_near(1590.0, 1310.0); }));
}

TEST(ServoMotors, StopLeavesTheWheelsAtNeutral) {
  auto p = pololu();
  p.watchdog = std::chrono::seconds(30);
  Rig rig(p);
  rig.motors->set_wheels(1.0, -1.0);
  ASSERT_TRUE(eventually([&] { return rig.pulses_near(1690.0, 1910.0); }));
  rig.motors->stop().wait();
  EXPECT_TRUE(eventually([&] { return rig.pulses_near(1490.0, 1510.0); }));
  EXPECT_EQ(rig.motors->link_state().status, LinkStatus::disconnected);
}

}  // namespace
}  // namespace minder::hw
