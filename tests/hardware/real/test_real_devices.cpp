// Real-hardware checks, built only with -DMINDER_HW_TESTS=ON and labelled `hw` (ctest -L hw).
// Each test reads its port from the environment and skips when it is not set:
//   MINDER_HW_PTZ_PORT (VISCA, 9600)     MINDER_HW_PTZ_MODEL (evi-d30 | fcb-ex480c)
//   MINDER_HW_SCIP2_PORT (URG, 19200)    MINDER_HW_LMS200_PORT (9600)
//   MINDER_HW_SERVO_PORT (Pololu mode)   MINDER_HW_RFLEX_PORT (115200)
// Nothing here makes the robot drive: the motor test only commands stop (neutral pulses).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include <minder/hardware/laser.hpp>
#include <minder/hardware/motors.hpp>
#include <minder/hardware/ptz.hpp>
#include <minder/hardware/serial_byte_port.hpp>
#include <minder/hardware/sonar.hpp>

#include "support/hw_wait.hpp"

namespace minder::hw {
namespace {

using test::eventually;

std::string port(const char* var) {
  const char* v = std::getenv(var);
  return v ? v : "";
}

#define MINDER_REQUIRE_PORT(var, name)                       \
  const std::string name = port(var);                        \
  if (name.empty()) GTEST_SKIP() << var << " is not set"

TEST(RealHardware, ViscaHeadMovesAndComesHome) {
  MINDER_REQUIRE_PORT("MINDER_HW_PTZ_PORT", path);
  ViscaParams p;
  if (const auto m = ptz_model_from_string(port("MINDER_HW_PTZ_MODEL"))) p.model = *m;
  test::IoThread io;
  auto ptz = make_visca_ptz(io.executor(), serial_port_opener(path, 9600), path, p);
  ptz->start();
  ASSERT_TRUE(eventually([&] { return ptz->link_state().status == LinkStatus::connected; }, std::chrono::seconds(10)));
  ptz->zoom_to(0.0);
  if (model_spec(p.model).pan_tilt) {
    ptz->move_to(10.0, 5.0);
    ASSERT_TRUE(eventually([&] {
      const auto s = ptz->status();
      return s.pan_deg && std::abs(*s.pan_deg - 10.0) < 0.5 && !s.moving;
    }, std::chrono::seconds(10)));
    ptz->home();
    ASSERT_TRUE(eventually([&] {
      const auto s = ptz->status();
      return s.pan_deg && std::abs(*s.pan_deg) < 0.5 && !s.moving;
    }, std::chrono::seconds(10)));
  }
  ptz->stop().wait();
}

TEST(RealHardware, HokuyoScans) {
  MINDER_REQUIRE_PORT("MINDER_HW_SCIP2_PORT", path);
  test::IoThread io;
  auto laser = make_scip2_laser(io.executor(), serial_port_opener(path, 19200), path, {});
  laser->start();
  ASSERT_TRUE(eventually([&] { return laser->scans_received() >= 10; }, std::chrono::seconds(10)));
  EXPECT_GT(summarize(*laser->last_scan()).valid, 100U);
  laser->stop().wait();
}

TEST(RealHardware, Lms200Scans) {
  MINDER_REQUIRE_PORT("MINDER_HW_LMS200_PORT", path);
  test::IoThread io;
  auto laser = make_lms200_laser(io.executor(), serial_port_opener(path, 9600), path, {});
  laser->start();
  ASSERT_TRUE(eventually([&] { return laser->scans_received() >= 3; }, std::chrono::seconds(20)));
  EXPECT_EQ(laser->last_scan()->ranges_m.size(), 361U);
  laser->stop().wait();
}

TEST(RealHardware, ServoControllerAcceptsNeutral) {
  MINDER_REQUIRE_PORT("MINDER_HW_SERVO_PORT", path);
  test::IoThread io;
  auto motors = make_servo_motors(io.executor(), serial_port_opener(path, 9600), path, {});
  motors->start();
  ASSERT_TRUE(eventually([&] { return motors->link_state().counters.messages_out >= 4; }));
  motors->set_wheels(0.0, 0.0);
  motors->stop().wait();
  EXPECT_EQ(motors->commands().left_pulse_us, 1500.0);
}

TEST(RealHardware, RflexSonarReports) {
  MINDER_REQUIRE_PORT("MINDER_HW_RFLEX_PORT", path);
  test::IoThread io;
  auto sonar = make_rflex_sonar(io.executor(), serial_port_opener(path, 115200), path, {});
  sonar->start();
  ASSERT_TRUE(eventually([&] { return sonar->sectors().has_value(); }, std::chrono::seconds(10)));
  sonar->stop().wait();
}

}  // namespace
}  // namespace minder::hw
