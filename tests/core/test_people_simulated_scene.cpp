// The simulated people scenes: each scanner's geometry and rate, deterministic for a seed, and
// labels only for people the scan actually sees.
#include <minder/eval/people/simulated_people.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace {

namespace people = minder::core::people;

TEST(PeopleSimulatedScene, ScannersHaveTheirBeamsAndRates) {
  for (const auto& [laser, beams] : {std::pair{people::urg04lx(), 682u}, std::pair{people::lms200(), 361u}}) {
    people::PeopleSceneParams p;
    p.laser = laser;
    p.duration_s = 10.0;
    const people::SimulatedPeopleScene scene(p);
    EXPECT_EQ(scene.scans(), static_cast<int>(10.0 * laser.rate_hz)) << laser.name;
    const auto s = scene.scan(3);
    EXPECT_EQ(s.scan.ranges_m.size(), beams) << laser.name;
    EXPECT_DOUBLE_EQ(s.scan.t_s, 3.0 / laser.rate_hz);
  }
}

TEST(PeopleSimulatedScene, SameSeedSameScansOtherSeedOtherScans) {
  people::PeopleSceneParams p;
  p.duration_s = 5.0;
  const people::SimulatedPeopleScene a(p), b(p);
  p.seed = 2;
  const people::SimulatedPeopleScene c(p);
  EXPECT_EQ(a.scan(20).scan.ranges_m, b.scan(20).scan.ranges_m);
  EXPECT_NE(a.scan(20).scan.ranges_m, c.scan(20).scan.ranges_m);
}

TEST(PeopleSimulatedScene, LabelledPeopleHaveEchoesOnTheirLegs) {
  people::PeopleSceneParams p;
  p.duration_s = 20.0;
  const people::SimulatedPeopleScene scene(p);
  std::size_t labels = 0;
  for (int k = 0; k < scene.scans(); ++k) {
    const auto s = scene.scan(k);
    for (const auto& person : s.people) {
      ++labels;
      int near = 0;
      for (std::size_t i = 0; i < s.scan.ranges_m.size(); ++i) {
        if (!s.scan.ranges_m[i]) continue;
        const double a = s.scan.bearing_rad(i), r = *s.scan.ranges_m[i];
        near += (Eigen::Vector2d(r * std::cos(a), r * std::sin(a)) - person.position).norm() < 0.35;
      }
      EXPECT_GE(near, 3) << "scan " << k << " person " << person.id;
    }
  }
  // Four walkers in view most of the time.
  EXPECT_GT(labels, static_cast<std::size_t>(2 * scene.scans()));
}

}  // namespace
