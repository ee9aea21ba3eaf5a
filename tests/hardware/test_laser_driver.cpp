// SCIP 2.0 and LMS200 drivers against their simulators, through real ptys.
#include <gtest/gtest.h>

#include <cmath>

#include <minder/hardware/laser.hpp>
#include <minder/hardware/serial_byte_port.hpp>
#include <minder/hardware/sim/laser_devices.hpp>

#include "support/hw_wait.hpp"

namespace minder::hw {
namespace {

using test::eventually;

const LinkParams kFastLink = test::fast_link();

// A wall at 4 m with a person 1.2 m away between 15° and 25° left, nothing behind the sensor.
std::optional<double> world(double bearing_deg) {
  if (bearing_deg >= 15.0 && bearing_deg <= 25.0) return 1.2;
  if (std::abs(bearing_deg) > 100.0) return std::nullopt;
  return 4.0;
}


TEST(Scip2Laser, ContinuousScansDecodeTheWorld) {
  test::IoThread io;
  sim::Scip2Sim sim({world, std::chrono::milliseconds(20)});
  auto laser = make_scip2_laser(io.executor(), serial_port_opener(sim.path(), 19200), sim.path(), {}, kFastLink);
  laser->start();
  ASSERT_TRUE(eventually([&] { return laser->scans_received() >= 3; }));
  const auto scan = laser->last_scan();
  ASSERT_TRUE(scan);
  EXPECT_EQ(scan->ranges_m.size(), 725U - 44U + 1U);
  EXPECT_NEAR(scan->angle_min_deg, (44 - 384) * 360.0 / 1024, 1e-9);
  EXPECT_NEAR(scan->angle_increment_deg, 360.0 / 1024, 1e-12);
  EXPECT_NEAR(*target_distance(*scan, 20.0), 1.2, 1e-3);
  EXPECT_NEAR(*target_distance(*scan, -40.0), 4.0, 1e-3);
  EXPECT_FALSE(target_distance(*scan, 119.0, 1.0));  // beyond the 5.6 m / no-echo region
  EXPECT_EQ(laser->link_state().status, LinkStatus::connected);
  EXPECT_EQ(laser->link_state().counters.discarded_bytes, 0U);
  EXPECT_TRUE(sim.with([](sim::Scip2Device& d) { return d.state().streaming; }));
  laser->stop().wait();
  // Shutdown switches the laser off (QT).
  EXPECT_TRUE(eventually([&] { return !sim.with([](sim::Scip2Device& d) { return d.state().laser_on; }); }));
}

TEST(Scip2Laser, OnDemandPollsWithGd) {
  test::IoThread io;
  sim::Scip2Sim sim({world, std::chrono::milliseconds(100)});
  Scip2Params p;
  p.mode = ScanMode::on_demand;
  p.poll_period = std::chrono::milliseconds(10);
  p.cluster = 3;
  auto laser = make_scip2_laser(io.executor(), serial_port_opener(sim.path(), 19200), sim.path(), p, kFastLink);
  laser->start();
  ASSERT_TRUE(eventually([&] { return laser->scans_received() >= 3; }));
  const auto scan = laser->last_scan();
  EXPECT_EQ(scan->ranges_m.size(), (725U - 44U) / 3U + 1U);
  EXPECT_NEAR(*target_distance(*scan, 20.0), 1.2, 1e-3);
  EXPECT_FALSE(sim.with([](sim::Scip2Device& d) { return d.state().streaming; }));
  laser->stop().wait();
}

TEST(Scip2Laser, UnplugThenReplugRestartsTheStream) {
  test::IoThread io;
  sim::Scip2Sim sim({world, std::chrono::milliseconds(20)});
  auto laser = make_scip2_laser(io.executor(), serial_port_opener(sim.path(), 19200), sim.path(), {}, kFastLink);
  laser->start();
  ASSERT_TRUE(eventually([&] { return laser->scans_received() >= 1; }));
  sim.unplug();
  ASSERT_TRUE(eventually([&] { return laser->link_state().status == LinkStatus::reconnecting; }));
  sim.replug();  // the URG reboots with the laser off: the driver must run its start-up again
  const auto before = laser->scans_received();
  ASSERT_TRUE(eventually([&] { return laser->scans_received() >= before + 3; }));
  EXPECT_EQ(laser->link_state().status, LinkStatus::connected);
  EXPECT_GE(laser->link_state().counters.reconnects, 1U);
  laser->stop().wait();
}

TEST(Lms200Laser, ContinuousStreamOf361Beams) {
  test::IoThread io;
  sim::Lms200Sim sim({world, std::chrono::milliseconds(20)});
  auto laser = make_lms200_laser(io.executor(), serial_port_opener(sim.path(), 9600), sim.path(), {}, kFastLink);
  laser->start();
  ASSERT_TRUE(eventually([&] { return laser->scans_received() >= 3; }));
  const auto scan = laser->last_scan();
  ASSERT_EQ(scan->ranges_m.size(), 361U);
  EXPECT_DOUBLE_EQ(scan->angle_min_deg, -90.0);
  EXPECT_DOUBLE_EQ(scan->angle_increment_deg, 0.5);
  EXPECT_NEAR(*target_distance(*scan, 20.0), 1.2, 1e-3);
  EXPECT_NEAR(*scan->ranges_m[180], 4.0, 1e-3);
  EXPECT_EQ(laser->link_state().status, LinkStatus::connected);
  laser->stop().wait();
  EXPECT_TRUE(eventually([&] { return !sim.with([](sim::Lms200Device& d) { return d.state().streaming; }); }));
}

TEST(Lms200Laser, OnDemandWithTheOneDegreeVariant) {
  test::IoThread io;
  sim::Lms200Sim sim({world, std::chrono::milliseconds(200)});
  Lms200Params p;
  p.mode = ScanMode::on_demand;
  p.poll_period = std::chrono::milliseconds(10);
  p.resolution_centideg = 100;
  auto laser = make_lms200_laser(io.executor(), serial_port_opener(sim.path(), 9600), sim.path(), p, kFastLink);
  laser->start();
  ASSERT_TRUE(eventually([&] { return laser->scans_received() >= 2; }));
  EXPECT_EQ(laser->last_scan()->ranges_m.size(), 181U);
  EXPECT_NEAR(*target_distance(*laser->last_scan(), 20.0), 1.2, 1e-3);
  laser->stop().wait();
}

TEST(Lms200Laser, RejectedVariantIsALinkErrorWithReason) {
  test::IoThread io;
  sim::Lms200Sim sim({world, std::chrono::milliseconds(20)});
  Lms200Params p;
  p.resolution_centideg = 25;  // 0.25° only exists for the 100° field: the device refuses
  auto laser = make_lms200_laser(io.executor(), serial_port_opener(sim.path(), 9600), sim.path(), p, kFastLink);
  laser->start();
  ASSERT_TRUE(eventually([&] { return laser->link_state().status == LinkStatus::error; }));
  EXPECT_EQ(laser->link_state().reason, "LMS200 rejected the scan variant");
  laser->stop().wait();
}

}  // namespace
}  // namespace minder::hw
