// The laser as an obstacle source: people other than the followed one and the scan's echoes slow,
// stop and steer the robot; the followed person's legs do not; a stale scan is not free space.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <minder/core/control/laser_obstacles.hpp>

namespace {
namespace c = minder::core::control;

// The echoes a person's two legs give, seen from the laser at `bearing_deg`, `range_m` (track).
std::vector<c::PolarPoint> legs_at(double bearing_deg, double range_m) {
  const double spread_deg = 0.125 / range_m * 57.3;  // each leg 12.5 cm off the track
  std::vector<c::PolarPoint> echoes;
  for (const double side : {-1.0, 1.0})
    for (const double d : {-0.3, 0.0, 0.3}) echoes.push_back({bearing_deg + side * spread_deg + d, range_m - 0.05});
  return echoes;
}

constexpr double kMaxAgeS = 0.6;

c::ObstacleDecision decide(const c::SectorMap& map, double age_s = 0.0) {
  return c::assess_laser_obstacles(c::LaserObstacleView{map, age_s}, kMaxAgeS);
}

TEST(LaserObstacles, PersonInThePathSlowsThenStops) {
  const auto far = decide(c::with_bodies({}, {{0.0, 2.0}}));
  EXPECT_DOUBLE_EQ(far.speed_scale, 1.0);
  EXPECT_FALSE(far.blocked);

  const auto near = decide(c::with_bodies({}, {{0.0, 0.9}}));
  EXPECT_FALSE(near.blocked);
  EXPECT_GT(near.speed_scale, 0.0);
  EXPECT_LT(near.speed_scale, 1.0);
  EXPECT_EQ(near.sector, 0u);

  const auto in_the_way = decide(c::with_bodies({}, {{0.0, 0.5}}));
  EXPECT_TRUE(in_the_way.blocked);
  EXPECT_DOUBLE_EQ(in_the_way.speed_scale, 0.0);
}

TEST(LaserObstacles, BodyCoversTheSectorsItSpans) {
  // A body half a sector off the centre line still fills the sector straight ahead.
  const auto map = c::with_bodies({}, {{8.0, 0.8}});
  ASSERT_TRUE(map[0]);
  EXPECT_NEAR(*map[0], 0.8 - c::LaserObstacleParams{}.body_radius_m, 1e-9);
  EXPECT_TRUE(map[1]);
  EXPECT_FALSE(map[16]);  // nothing behind
  EXPECT_FALSE(map[31]);  // nor beyond the body's edge
  // A far body narrower than a sector still fills the sector it stands in.
  EXPECT_TRUE(c::with_bodies({}, {{5.0, 4.0}})[0]);
}

TEST(LaserObstacles, PersonToOneSideSteersTowardTheOther) {
  EXPECT_LT(decide(c::with_bodies({}, {{20.0, 0.8}})).steer_dps, 0.0);   // on the left: turn right
  EXPECT_GT(decide(c::with_bodies({}, {{-20.0, 0.8}})).steer_dps, 0.0);  // on the right: turn left
}

TEST(LaserObstacles, FollowedPersonsLegsAreNotObstacles) {
  const auto legs = legs_at(0.0, 0.6);
  const auto with_followed = decide(c::echo_sectors(legs, c::PolarPoint{0.0, 0.6}));
  EXPECT_DOUBLE_EQ(with_followed.speed_scale, 1.0);
  EXPECT_FALSE(with_followed.sector);
  // The same legs with nobody followed are somebody in the way.
  EXPECT_LT(decide(c::echo_sectors(legs, std::nullopt)).speed_scale, 1.0);
}

TEST(LaserObstacles, SomeoneBetweenRobotAndFollowedStaysAnObstacle) {
  auto echoes = legs_at(0.0, 1.4);                  // the followed person
  for (const auto& e : legs_at(2.0, 0.35)) echoes.push_back(e);  // a guest crossing in front
  const auto d = decide(c::echo_sectors(echoes, c::PolarPoint{0.0, 1.4}));
  EXPECT_TRUE(d.blocked);
  ASSERT_TRUE(d.range_m);
  EXPECT_LT(*d.range_m, 0.5);
}

TEST(LaserObstacles, WallEchoesAheadBlock) {
  std::vector<c::PolarPoint> wall;
  for (double b = -40.0; b <= 40.0; b += 0.36) wall.push_back({b, 0.3});
  EXPECT_TRUE(decide(c::echo_sectors(wall, std::nullopt)).blocked);
  // Invalid echoes say nothing.
  EXPECT_DOUBLE_EQ(decide(c::echo_sectors({{0.0, -1.0}, {std::numeric_limits<double>::quiet_NaN(), 0.2}}, std::nullopt)).speed_scale, 1.0);
}

TEST(LaserObstacles, StaleViewIsNotFreeSpace) {
  const auto fresh = decide({}, kMaxAgeS / 2.0);
  EXPECT_FALSE(fresh.blocked);
  EXPECT_DOUBLE_EQ(fresh.speed_scale, 1.0);
  const auto stale = decide({}, kMaxAgeS * 2.0);
  EXPECT_TRUE(stale.blocked);
  EXPECT_DOUBLE_EQ(stale.speed_scale, 0.0);
}

TEST(LaserObstacles, PersonAtBearingTakesTheNearestWithinTheGate) {
  const std::vector<c::PolarPoint> people{{30.0, 1.0}, {4.0, 1.2}, {-2.0, 2.0}};
  EXPECT_EQ(c::person_at_bearing(people, 0.0), 2u);
  EXPECT_EQ(c::person_at_bearing(people, 5.0), 1u);
  EXPECT_FALSE(c::person_at_bearing(people, -60.0));
  EXPECT_FALSE(c::person_at_bearing({}, 0.0));
}

TEST(LaserObstacles, MostCautiousKeepsTheSlowerAndTheNearer) {
  c::SectorMap near{}, far{};
  near[1] = 0.5;   // left, close
  far[31] = 0.8;   // right, further
  const auto a = c::assess_obstacles(near, std::nullopt), b = c::assess_obstacles(far, std::nullopt);
  const auto m = c::most_cautious(b, a);
  EXPECT_DOUBLE_EQ(m.speed_scale, std::min(a.speed_scale, b.speed_scale));
  EXPECT_EQ(m.sector, 1u);
  EXPECT_DOUBLE_EQ(m.steer_dps, a.steer_dps);
  EXPECT_TRUE(c::most_cautious(c::ObstacleDecision{}, decide({}, 10.0)).blocked);
}

TEST(ObstacleSectors, BearingsMapToTheirSectors) {
  EXPECT_EQ(c::sector_of_bearing(0.0), 0u);
  EXPECT_EQ(c::sector_of_bearing(5.0), 0u);
  EXPECT_EQ(c::sector_of_bearing(6.0), 1u);
  EXPECT_EQ(c::sector_of_bearing(-11.25), 31u);
  EXPECT_EQ(c::sector_of_bearing(180.0), 16u);
  EXPECT_EQ(c::sector_of_bearing(-180.0), 16u);
  EXPECT_EQ(c::sector_of_bearing(370.0), 1u);
  EXPECT_DOUBLE_EQ(c::sector_bearing_deg(31), -11.25);
  EXPECT_DOUBLE_EQ(c::bearing_gap_deg(170.0, -170.0), 20.0);
}

}  // namespace
