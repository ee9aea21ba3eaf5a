// Jump-distance segmentation and the leg rule set on scans rendered from placed cylinders and
// walls, on both configured scanners' geometries.
#include <minder/core/people/segments.hpp>
#include <minder/eval/people/simulated_people.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace {

namespace people = minder::core::people;

people::Cylinder at(double range, double bearing_deg, double radius) {
  const double a = bearing_deg * M_PI / 180.0;
  return {{range * std::cos(a), range * std::sin(a)}, radius};
}

std::vector<people::SegmentFeatures> features(const people::PlanarScan& scan) {
  std::vector<people::SegmentFeatures> out;
  for (const auto& s : people::segment_scan(scan)) out.push_back(people::features_of(s));
  return out;
}

class PeopleSegments : public ::testing::TestWithParam<people::SimulatedLaser> {};

TEST_P(PeopleSegments, JumpDistanceSplitsObjectsAndKeepsEachWhole) {
  const auto scan = people::render_cylinders(GetParam(), {at(2.0, 0.0, 0.06), at(2.0, 10.0, 0.06), at(3.0, -20.0, 0.2)}, 0.0);
  const auto segs = people::segment_scan(scan);
  ASSERT_EQ(segs.size(), 3u);
  for (const auto& s : segs) EXPECT_GE(s.points.size(), 3u);
}

TEST_P(PeopleSegments, DroppedBeamInsideALegDoesNotSplitIt) {
  auto scan = people::render_cylinders(GetParam(), {at(1.5, 0.0, 0.07)}, 0.0);
  std::size_t first = 0;
  while (!scan.ranges_m[first]) ++first;
  scan.ranges_m[first + 2] = std::nullopt;
  EXPECT_EQ(people::segment_scan(scan).size(), 1u);
}

TEST_P(PeopleSegments, LegIsOneLegAndTwoTouchingLegsAreTwo) {
  const auto leg = features(people::render_cylinders(GetParam(), {at(2.0, 5.0, 0.06)}, 0.0));
  ASSERT_EQ(leg.size(), 1u);
  EXPECT_EQ(people::classify(leg[0]), people::LegShape::one_leg);
  // Two legs side by side, touching: one segment that is split into two leg detections.
  const auto pair = people::render_cylinders(GetParam(), {at(1.8, -1.9, 0.06), at(1.8, 1.9, 0.06)}, 0.0);
  ASSERT_EQ(features(pair).size(), 1u);
  EXPECT_EQ(people::classify(features(pair)[0]), people::LegShape::two_legs);
  const auto legs = people::detect_legs(pair);
  ASSERT_EQ(legs.size(), 2u);
  EXPECT_NEAR((legs[0].position - legs[1].position).norm(), 0.12, 0.05);
}

TEST_P(PeopleSegments, TwoLegsSeenObliquelyAreCutWhereTheyMeet) {
  // A person 20 degrees aside with the legs side by side across the robot's heading, touching or
  // 0.18 m apart centre to centre: the nearer leg returns more echoes than the farther one, and
  // the two come within the jump distance of each other. Each leg is found, where it stands.
  for (const double spread : {0.12, 0.18})
    for (const double range : {0.8, 1.2}) {
      const Eigen::Vector2d centre = at(range, 20.0, 0.0).centre, across{0.0, spread / 2.0};
      const std::vector<people::Cylinder> legs{{centre + across, 0.06}, {centre - across, 0.06}};
      const auto found = people::detect_legs(people::render_cylinders(GetParam(), legs, 0.0));
      ASSERT_EQ(found.size(), 2u) << range << " m, " << spread << " m apart";
      for (const auto& leg : legs) {
        double nearest = 1e9;
        for (const auto& f : found) nearest = std::min(nearest, (f.position - leg.centre).norm());
        EXPECT_LT(nearest, 0.05) << range << " m, " << spread << " m apart";
      }
    }
}

TEST_P(PeopleSegments, LegJustInFrontOfAnotherIsALeg) {
  // A leg 0.9 m ahead and, a hand behind it and to one side, another leg: one jump-distance run
  // whose chord runs along the line of sight. The near leg is found where it stands.
  const people::Cylinder near = at(0.9, 0.0, 0.06), behind = at(1.02, -5.0, 0.06);
  const auto scan = people::render_cylinders(GetParam(), {near, behind}, 0.0);
  const auto found = people::detect_legs(scan);
  ASSERT_FALSE(found.empty());
  double nearest = 1e9;
  for (const auto& f : found) nearest = std::min(nearest, (f.position - near.centre).norm());
  EXPECT_LT(nearest, 0.05);
}

TEST_P(PeopleSegments, ChairAndTableLegsAreNotLegs) {
  for (const double radius : {0.015, 0.03}) {
    const auto f = features(people::render_cylinders(GetParam(), {at(1.5, 0.0, radius)}, 0.0));
    for (const auto& s : f) EXPECT_EQ(people::classify(s), people::LegShape::none) << "radius " << radius;
  }
}

TEST_P(PeopleSegments, FlatWallPieceIsNotALeg) {
  // A 0.2 m wide board square to the beam at 2 m, and one seen at 45 degrees.
  for (const double slant : {0.0, 45.0}) {
    people::PlanarScan scan;
    scan.angle_increment_rad = GetParam().increment_deg * M_PI / 180.0;
    scan.angle_min_rad = -0.2;
    const double s = slant * M_PI / 180.0;
    const Eigen::Vector2d centre{2.0, 0.0}, along{-std::sin(s), std::cos(s)}, normal{std::cos(s), std::sin(s)};
    for (double a = scan.angle_min_rad; a <= 0.2; a += scan.angle_increment_rad) {
      const Eigen::Vector2d dir{std::cos(a), std::sin(a)};
      const double t = centre.dot(normal) / dir.dot(normal);
      const bool on_board = std::abs((t * dir - centre).dot(along)) <= 0.1;
      scan.ranges_m.push_back(on_board ? std::optional<float>(static_cast<float>(t)) : std::nullopt);
    }
    const auto f = features(scan);
    ASSERT_EQ(f.size(), 1u);
    EXPECT_EQ(people::classify(f[0]), people::LegShape::none) << "slant " << slant;
  }
}

TEST_P(PeopleSegments, WallSeenBetweenTwoLegsIsNotALeg) {
  // Two legs 0.18 m apart at 2 m in front of a wall at 4 m: the wall shows through the gap.
  auto scan = people::render_cylinders(GetParam(), {{{2.0, 0.09}, 0.06}, {{2.0, -0.09}, 0.06}}, 0.0);
  for (std::size_t i = 0; i < scan.ranges_m.size(); ++i) {
    const double a = scan.bearing_rad(i);
    if (!scan.ranges_m[i] && std::abs(a) < 0.5) scan.ranges_m[i] = static_cast<float>(4.0 / std::cos(a));
  }
  const auto segs = people::segment_scan(scan);
  int through_gap = 0;
  for (const auto& s : segs) {
    const auto f = people::features_of(s);
    if (f.range_m > 3.0 && f.seen_through_gap) {
      ++through_gap;
      EXPECT_EQ(people::classify(f), people::LegShape::none);
    }
  }
  EXPECT_EQ(through_gap, 1);
  EXPECT_EQ(people::detect_legs(scan).size(), 2u);
}

TEST_P(PeopleSegments, WallRunAlongTheLineOfSightIsNotALeg) {
  // A 0.11 m board along the line of sight (parallel to x, 0.5 m to the left, 1.0-1.11 m ahead),
  // seen about 64 degrees off its normal: leg-wide and too narrow for the flatness rule, but a
  // run away from the sensor.
  people::PlanarScan scan;
  scan.angle_increment_rad = GetParam().increment_deg * M_PI / 180.0;
  scan.angle_min_rad = 0.3;
  for (double a = scan.angle_min_rad; a <= 0.6; a += scan.angle_increment_rad) {
    const double x = 0.5 / std::tan(a);
    scan.ranges_m.push_back(x >= 1.0 && x <= 1.11 ? std::optional<float>(static_cast<float>(0.5 / std::sin(a)))
                                                  : std::nullopt);
  }
  int legsized = 0;  // segments with enough points and a leg's width, were they facing the sensor
  for (const auto& s : people::segment_scan(scan)) {
    const auto f = people::features_of(s);
    if (f.points >= 3 && f.width_m >= 0.07 && f.width_m < 0.10) {
      ++legsized;
      EXPECT_GT(f.obliquity, 0.7);
    }
    EXPECT_EQ(people::classify(f), people::LegShape::none);
  }
  EXPECT_GT(legsized, 0);
}

INSTANTIATE_TEST_SUITE_P(Scanners, PeopleSegments, ::testing::Values(people::urg04lx(), people::lms200()),
                         [](const ::testing::TestParamInfo<people::SimulatedLaser>& p) { return p.param.name; });

}  // namespace
