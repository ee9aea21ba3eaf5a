// The people tracker on scans from both configured lasers, end to end: the SCIP 2.0 and LMS200
// device simulators render a standing person and a wall, the real drivers decode the bytes through
// a pty, and the converted scans give one person track where the person stands.
#include <minder/core/people/person_tracker.hpp>
#include <minder/hardware/laser.hpp>
#include <minder/hardware/serial_byte_port.hpp>
#include <minder/hardware/sim/laser_devices.hpp>
#include <minder/server/people/laser_scan.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "support/hw_wait.hpp"
#include "support/standing_person.hpp"

namespace {

namespace people = minder::core::people;
namespace hw = minder::hw;

const Eigen::Vector2d& kPerson = minder::test::kStandingPerson;
constexpr auto world = minder::test::standing_person_world;

// Feeds every new scan of `laser` to a tracker until `scans` arrived.
std::vector<people::PersonTrack> track(hw::LaserDriver& laser, std::size_t scans) {
  people::PersonTracker tracker;
  std::uint64_t seen = 0;
  const bool done = minder::test::eventually([&] {
    if (laser.scans_received() != seen) {
      seen = laser.scans_received();
      tracker.update(minder::server::to_planar_scan(*laser.last_scan()));
    }
    return seen >= scans;
  });
  EXPECT_TRUE(done);
  return tracker.people();
}

// Starts the laser, tracks ten of its scans, stops it: exactly the person is found.
void expect_the_person(hw::LaserDriver& laser) {
  laser.start();
  const auto found = track(laser, 10);
  laser.stop().wait();
  ASSERT_EQ(found.size(), 1u);
  EXPECT_LT((found[0].position - kPerson).norm(), 0.08);
}

TEST(LaserPeople, Scip2ScansShowThePerson) {
  minder::test::IoThread io;
  hw::sim::Scip2Sim sim({world, std::chrono::milliseconds(20)});
  expect_the_person(*hw::make_scip2_laser(io.executor(), hw::serial_port_opener(sim.path(), 19200), sim.path(), {},
                                          minder::test::fast_link()));
}

TEST(LaserPeople, Lms200ScansShowThePerson) {
  minder::test::IoThread io;
  hw::sim::Lms200Sim sim({world, std::chrono::milliseconds(20)});
  expect_the_person(*hw::make_lms200_laser(io.executor(), hw::serial_port_opener(sim.path(), 9600), sim.path(), {},
                                           minder::test::fast_link()));
}

TEST(LaserPeople, ConversionKeepsBearingsRangesAndTime) {
  hw::LaserScan s;
  s.angle_min_deg = -90.0;
  s.angle_increment_deg = 0.5;
  s.ranges_m = {1.5f, std::nullopt, 2.0f};
  s.stamp = std::chrono::system_clock::time_point(std::chrono::milliseconds(1'700'000'000'250));
  const auto p = minder::server::to_planar_scan(s);
  EXPECT_DOUBLE_EQ(p.t_s, 1'700'000'000.25);
  EXPECT_NEAR(p.bearing_rad(2), -89.0 * std::numbers::pi / 180.0, 1e-12);
  EXPECT_EQ(p.ranges_m, s.ranges_m);
}

}  // namespace
