// The laser people tracker on the simulated robot's scans of one person in front of it: the
// world's leg cylinders (standing, and walking in place through the gait; walking away, towards
// the robot and across) are swept at the configured scanners' bearings, as the device simulators
// sweep them, and the legs and the person are found on nearly every scan from 0.8 to 3 m, straight
// ahead and 20 degrees to either side.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include <minder/core/people/person_tracker.hpp>
#include <minder/core/people/segments.hpp>
#include <minder/eval/people/simulated_people.hpp>
#include <minder/server/sim/world.hpp>

namespace minder::server::sim {
namespace {

namespace people = core::people;
constexpr double kRad = std::numbers::pi / 180.0;
constexpr int kScans = 20;
constexpr double kScanPeriodS = 0.1;
constexpr double kWalkMps = 0.6;
constexpr double kNearM = 0.3;  // a leg or a track this close to the person's centre is theirs

// One sweep of the room as the laser sees it: the world's laser ranges (from the robot's front
// edge) at the scanner's bearings, in whole millimetres.
people::PlanarScan sweep(const World& w, const people::SimulatedLaser& laser, double t_s) {
  people::PlanarScan s;
  s.t_s = t_s;
  s.angle_min_rad = laser.angle_min_deg * kRad;
  s.angle_increment_rad = laser.increment_deg * kRad;
  const int beams = static_cast<int>(std::lround((laser.angle_max_deg - laser.angle_min_deg) / laser.increment_deg)) + 1;
  for (int i = 0; i < beams; ++i) {
    const auto r = w.range(laser.angle_min_deg + laser.increment_deg * i, laser.max_range_m, World::Sees::legs);
    s.ranges_m.push_back(r ? std::optional<float>(static_cast<float>(std::round(*r * 1000.0) / 1000.0)) : std::nullopt);
  }
  return s;
}

struct Placement {
  double range_m;    // from the robot's front edge to the person's centre
  double bearing_deg;
  double walk_deg;   // walking direction in the robot's frame: 0 away from it, 180 towards it
  bool walking;
};

std::string name_of(const Placement& p) {
  return std::to_string(p.range_m).substr(0, 3) + " m at " + std::to_string(static_cast<int>(p.bearing_deg)) + " deg, " +
         (p.walking ? "walking " : "standing, last walked ") + std::to_string(static_cast<int>(p.walk_deg)) + " deg";
}

struct Seen {
  int scans_with_a_leg = 0;
  int scans_with_the_person = 0;
};

// kScans sweeps of one person at `at` (the robot at the origin looking along +x), each leg
// detection and each reported track compared with where the person stands.
Seen watch(const Placement& at, const people::SimulatedLaser& laser) {
  WorldParams room;
  room.width_m = 10.0, room.depth_m = 10.0;
  const Pose robot{1.0, 0.0, 0.0};
  const double a = at.bearing_deg * kRad, from_centre = at.range_m + room.robot_half_m;
  // Where the laser sees the person's centre: ranges from the front edge along rays from the
  // robot's centre (World::range).
  const Eigen::Vector2d person{at.range_m * std::cos(a), at.range_m * std::sin(a)};
  Person p;
  p.x = robot.x + from_centre * std::cos(a), p.y = robot.y + from_centre * std::sin(a);
  p.walk_deg = at.walk_deg;
  people::PersonTracker tracker;
  Seen seen;
  for (int k = 0; k < kScans; ++k) {
    // Walking in place: the gait advances as if the person had walked kWalkMps.
    p.swing = at.walking ? 1.0 : 0.0;
    p.gait_phase = at.walking ? 2.0 * std::numbers::pi * kWalkMps * kScanPeriodS * k / kStrideM : 0.0;
    const World w(room, robot, {p});
    const auto scan = sweep(w, laser, kScanPeriodS * k);
    for (const auto& leg : people::detect_legs(scan))
      if ((leg.position - person).norm() < kNearM) {
        ++seen.scans_with_a_leg;
        break;
      }
    tracker.update(scan);
    for (const auto& t : tracker.people())
      if ((t.position - person).norm() < kNearM) {
        ++seen.scans_with_the_person;
        break;
      }
  }
  return seen;
}

class SimLaserLegs : public ::testing::TestWithParam<people::SimulatedLaser> {};

TEST_P(SimLaserLegs, OnePersonAheadIsSeenOnNearlyEveryScan) {
  // One scan in kScans may miss the legs; the tracker reports the person from its third scan
  // with legs on (confirm_hits), so it may miss that many.
  const int legs_at_least = kScans - 1, person_at_least = kScans - people::PersonTrackerParams{}.confirm_hits;
  for (const double range : {0.8, 1.0, 1.2, 1.5, 2.0, 3.0})
    for (const double bearing : {-20.0, 0.0, 20.0})
      for (const double walk : {0.0, 90.0, 180.0})
        for (const bool walking : {false, true}) {
          const Placement at{range, bearing, walk, walking};
          const Seen seen = watch(at, GetParam());
          EXPECT_GE(seen.scans_with_a_leg, legs_at_least) << name_of(at);
          EXPECT_GE(seen.scans_with_the_person, person_at_least) << name_of(at);
        }
}

INSTANTIATE_TEST_SUITE_P(Scanners, SimLaserLegs, ::testing::Values(people::urg04lx(), people::lms200()),
                         [](const ::testing::TestParamInfo<people::SimulatedLaser>& p) { return p.param.name; });

}  // namespace
}  // namespace minder::server::sim
