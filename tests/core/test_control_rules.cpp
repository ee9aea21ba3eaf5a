// Fahn & Wang's rules (Eq. 31–33) at their pixel boundaries, the multimodal paper's velocity
// bound and the sonar obstacle logic.
#include <gtest/gtest.h>

#include <minder/core/control/obstacles.hpp>
#include <minder/core/control/paper_rules.hpp>
#include <minder/core/control/velocity_bound.hpp>

namespace c = minder::core::control;

TEST(PaperRules, TiltAtThePaperPixelsOn320x240) {
  EXPECT_EQ(c::paper_tilt_rule(49.0, 240), c::PtzCommand::up);
  EXPECT_EQ(c::paper_tilt_rule(50.0, 240), c::PtzCommand::up);
  EXPECT_EQ(c::paper_tilt_rule(51.0, 240), c::PtzCommand::none);
  EXPECT_EQ(c::paper_tilt_rule(120.0, 240), c::PtzCommand::none);
  EXPECT_EQ(c::paper_tilt_rule(189.0, 240), c::PtzCommand::none);
  EXPECT_EQ(c::paper_tilt_rule(190.0, 240), c::PtzCommand::down);
  EXPECT_EQ(c::paper_tilt_rule(239.0, 240), c::PtzCommand::down);
}

TEST(PaperRules, TurnAtThePaperPixelsOn320x240) {
  EXPECT_EQ(c::paper_turn_rule(100.0, 320), c::WheelCommand::left);
  EXPECT_EQ(c::paper_turn_rule(101.0, 320), c::WheelCommand::stop);
  EXPECT_EQ(c::paper_turn_rule(160.0, 320), c::WheelCommand::stop);
  EXPECT_EQ(c::paper_turn_rule(219.0, 320), c::WheelCommand::stop);
  EXPECT_EQ(c::paper_turn_rule(220.0, 320), c::WheelCommand::right);
}

TEST(PaperRules, FractionsScaleToOtherFrameSizes) {
  EXPECT_EQ(c::paper_turn_rule(200.0, 640), c::WheelCommand::left);   // 100 of 320
  EXPECT_EQ(c::paper_turn_rule(201.0, 640), c::WheelCommand::stop);
  EXPECT_EQ(c::paper_tilt_rule(380.0, 480), c::PtzCommand::down);     // 190 of 240
  EXPECT_EQ(c::paper_tilt_rule(379.0, 480), c::PtzCommand::none);
}

TEST(PaperRules, DistanceAtThePaperCentimetres) {
  EXPECT_EQ(c::paper_distance_rule(59.9), c::WheelCommand::backward);
  EXPECT_EQ(c::paper_distance_rule(60.0), c::WheelCommand::backward);
  EXPECT_EQ(c::paper_distance_rule(60.1), c::WheelCommand::stop);
  EXPECT_EQ(c::paper_distance_rule(119.9), c::WheelCommand::stop);
  EXPECT_EQ(c::paper_distance_rule(120.0), c::WheelCommand::forward);
}

TEST(VelocityBound, ReproducesPaper2) {
  EXPECT_NEAR(c::velocity_bound_mps(0.5, 1.0 / 20.0), 1.6, 1e-9);
  EXPECT_NEAR(c::velocity_bound_mps(0.5, 1.0 / 10.0), 0.8, 1e-9);  // slower processing, lower bound
}

TEST(Obstacles, FreeMapChangesNothing) {
  const auto d = c::assess_obstacles({}, std::nullopt);
  EXPECT_FALSE(d.blocked);
  EXPECT_DOUBLE_EQ(d.speed_scale, 1.0);
  EXPECT_DOUBLE_EQ(d.steer_dps, 0.0);
  EXPECT_FALSE(d.sector);
}

TEST(Obstacles, SlowsThenStopsAsTheWayAheadCloses) {
  c::SectorMap m{};
  m[0] = 0.7;
  const auto slow = c::assess_obstacles(m, std::nullopt);
  EXPECT_FALSE(slow.blocked);
  EXPECT_GT(slow.speed_scale, 0.0);
  EXPECT_LT(slow.speed_scale, 1.0);
  EXPECT_EQ(slow.sector, 0u);
  m[0] = 0.3;
  const auto stop = c::assess_obstacles(m, std::nullopt);
  EXPECT_TRUE(stop.blocked);
  EXPECT_DOUBLE_EQ(stop.speed_scale, 0.0);
}

TEST(Obstacles, SteersTowardTheFreerSide) {
  c::SectorMap m{};
  m[1] = 0.5;  // 11.25° to the left (CCW)
  EXPECT_LT(c::assess_obstacles(m, std::nullopt).steer_dps, 0.0);  // turn right
  c::SectorMap r{};
  r[31] = 0.5;  // 11.25° to the right
  EXPECT_GT(c::assess_obstacles(r, std::nullopt).steer_dps, 0.0);
}

TEST(Obstacles, SomethingRightBesideTheBodyInItsPathBlocksForwardMotion) {
  c::SectorMap m{};
  m[4] = 0.05;  // 45° to the left, outside the cone, almost touching: the front corner's path
  const auto d = c::assess_obstacles(m, std::nullopt);
  EXPECT_TRUE(d.blocked);
  EXPECT_EQ(d.sector, 4u);
  EXPECT_LT(d.steer_dps, 0.0);  // away from it
  m[4] = 0.5;  // beside, with room: not in the way
  EXPECT_DOUBLE_EQ(c::assess_obstacles(m, std::nullopt).speed_scale, 1.0);
}

// A person standing right beside the body, clear of its path, does not hold the robot: it drives
// on past them, but does not turn toward them.
TEST(Obstacles, SomethingRightBesideTheBodyClearOfItsPathIsDrivenPastWithoutTurningToIt) {
  c::SectorMap m{};
  m[7] = 0.15;  // 78.75° to the left, almost touching, beside the body
  const auto d = c::assess_obstacles(m, 0.0);
  EXPECT_FALSE(d.blocked);
  EXPECT_DOUBLE_EQ(d.speed_scale, 1.0);
  EXPECT_TRUE(d.no_turn_left);
  EXPECT_FALSE(d.no_turn_right);
  EXPECT_DOUBLE_EQ(c::turn_allowed(0.2, d), 0.0);    // toward it: refused
  EXPECT_DOUBLE_EQ(c::turn_allowed(-0.2, d), -0.2);  // away from it: as wanted
  c::SectorMap r{};
  r[32 - 5] = 0.15;  // 56.25° to the right: at its sector's nearest edge (50.6°) 0.27 m off the line
  const auto e = c::assess_obstacles(r, std::nullopt);
  EXPECT_FALSE(e.blocked);
  EXPECT_TRUE(e.no_turn_right);
  EXPECT_DOUBLE_EQ(c::turn_allowed(-0.2, e), 0.0);
  // Backing up past it is not allowed: backing does not hold its turn.
  c::SectorMap b{};
  b[16 - 6] = 0.15;  // 112.5°: 67.5° off straight behind
  EXPECT_DOUBLE_EQ(c::assess_obstacles(b, std::nullopt).reverse_scale, 0.0);
}

TEST(Obstacles, BackingUpSlowsThenStopsForWhatIsBehind) {
  EXPECT_DOUBLE_EQ(c::assess_obstacles({}, std::nullopt).reverse_scale, 1.0);
  c::SectorMap m{};
  m[16] = 0.6;  // straight behind
  const auto slow = c::assess_obstacles(m, std::nullopt);
  EXPECT_GT(slow.reverse_scale, 0.0);
  EXPECT_LT(slow.reverse_scale, 1.0);
  EXPECT_DOUBLE_EQ(slow.speed_scale, 1.0);  // forward is free
  m[16] = 0.2;
  EXPECT_DOUBLE_EQ(c::assess_obstacles(m, std::nullopt).reverse_scale, 0.0);
  c::SectorMap ahead{};
  ahead[0] = 0.2;
  EXPECT_DOUBLE_EQ(c::assess_obstacles(ahead, std::nullopt).reverse_scale, 1.0);
}

TEST(Obstacles, IgnoresBehindAndTheFollowedPerson) {
  c::SectorMap m{};
  m[16] = 0.2;  // straight behind
  EXPECT_FALSE(c::assess_obstacles(m, std::nullopt).blocked);
  c::SectorMap p{};
  p[0] = 0.7;  // the person being followed, straight ahead
  EXPECT_DOUBLE_EQ(c::assess_obstacles(p, 0.0).speed_scale, 1.0);
  p[0] = 0.3;  // ... but not when too close
  EXPECT_TRUE(c::assess_obstacles(p, 0.0).blocked);
}
