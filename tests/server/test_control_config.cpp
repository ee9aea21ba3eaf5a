// The "control" config section → ControlParams: values land where they belong, errors name the
// dotted key.
#include <gtest/gtest.h>

#include <minder/server/config_error.hpp>
#include <minder/server/control/control_config.hpp>

#include <minder/core/control/obstacles.hpp>

namespace minder::server {
namespace {

std::string error_key(const nlohmann::json& j) {
  try {
    (void)parse_control_config(j);
  } catch (const ConfigError& e) {
    return e.key;
  }
  return "";
}

TEST(ControlConfig, ValuesReachTheParams) {
  const auto p = parse_control_config(nlohmann::json::parse(R"({
    "mode": "manual", "method": "paper", "follow_nearest": true, "stall_timeout_ms": 250,
    "target_distance_cm": 100, "pd": {"pan_kp": 3.0, "dead_band_deg": 2.0},
    "obstacles": {"stop_cm": 40, "slow_cm": 80, "body_half_cm": 30, "pass_clear_cm": 8}, "paper": {"drive_speed": 0.4}})"));
  EXPECT_EQ(p.mode, ControlMode::manual);
  EXPECT_EQ(p.controller.method, "paper");
  EXPECT_TRUE(p.follow_nearest);
  EXPECT_EQ(p.stall_timeout, std::chrono::milliseconds(250));
  EXPECT_DOUBLE_EQ(p.controller.target_distance_cm, 100.0);
  EXPECT_DOUBLE_EQ(p.controller.pan_kp, 3.0);
  EXPECT_DOUBLE_EQ(p.controller.dead_band_deg, 2.0);
  EXPECT_DOUBLE_EQ(p.obstacles.stop_m, 0.40);
  EXPECT_DOUBLE_EQ(p.obstacles.slow_m, 0.80);
  EXPECT_DOUBLE_EQ(p.obstacles.body_half_m, 0.30);
  EXPECT_DOUBLE_EQ(p.obstacles.pass_clear_m, 0.08);
  EXPECT_DOUBLE_EQ(p.controller.paper_drive_speed, 0.4);
  EXPECT_EQ(parse_control_config(nlohmann::json::object()).controller.method, "default");
}

TEST(ControlConfig, SchemaDefaultsEqualTheParamsDefaults) {
  // The reader fills every absent key from the schema; code that builds ControlParams without the
  // server gets its written-in defaults, which must be the same.
  const auto p = parse_control_config(nlohmann::json::object());
  EXPECT_EQ(p, ControlParams{});
}

// An obstacle 15 cm from the body's edge, beside it on the left (sector 5, 56.25°): clear of the
// default body's path, so the robot drives past it without turning toward it; in the path of a
// wider body, or of one that wants more room to pass, so it stops the robot.
TEST(ControlConfig, TheBodyWidthAndPassingRoomDecideWhatTheObstacleAvoidanceLetsPass) {
  core::control::SectorMap sectors{};
  sectors[5] = 0.15;
  const auto decide = [&](const nlohmann::json& obstacles) {
    return core::control::assess_obstacles(sectors, std::nullopt, parse_control_config({{"obstacles", obstacles}}).obstacles);
  };
  const auto by_default = decide(nlohmann::json::object());
  EXPECT_FALSE(by_default.blocked);
  EXPECT_TRUE(by_default.no_turn_left) << "driven past, not turned toward";
  EXPECT_TRUE(decide({{"body_half_cm", 30}}).blocked) << "in a wider body's path";
  EXPECT_TRUE(decide({{"pass_clear_cm", 10}}).blocked) << "too little room to pass";
}

TEST(ControlConfig, ErrorsNameTheDottedKey) {
  EXPECT_EQ(error_key({{"mode", "dance"}}), "control.mode");
  EXPECT_EQ(error_key({{"method", 3}}), "control.method");
  EXPECT_EQ(error_key({{"pd", {{"pan_kp", -1}}}}), "control.pd.pan_kp");
  EXPECT_EQ(error_key({{"pd", {{"bogus", 1}}}}), "control.pd.bogus");
  EXPECT_EQ(error_key({{"stall_timeout_ms", "x"}}), "control.stall_timeout_ms");
  EXPECT_EQ(error_key({{"obstacles", {{"stop_cm", 50}, {"slow_cm", 40}}}}), "control.obstacles.slow_cm");
  EXPECT_EQ(error_key({{"obstacles", {{"body_half_cm", 2}}}}), "control.obstacles.body_half_cm");
  EXPECT_EQ(error_key({{"obstacles", {{"pass_clear_cm", -1}}}}), "control.obstacles.pass_clear_cm");
  EXPECT_EQ(error_key({{"obstacles", {{"pass_clear_cm", "wide"}}}}), "control.obstacles.pass_clear_cm");
  EXPECT_EQ(error_key({{"pd", {{"dead_band_deg", 8}, {"dead_band_exit_deg", 5}}}}), "control.pd.dead_band_exit_deg");
  EXPECT_EQ(error_key(nlohmann::json::array()), "control");
}

}  // namespace
}  // namespace minder::server
