// Built-in scenarios are seeded and well-formed; the "sim" config section parses with dotted-key
// errors.
#include <gtest/gtest.h>

#include <algorithm>

#include <minder/server/config_error.hpp>
#include <minder/server/sim/scenarios.hpp>
#include <minder/server/sim/sim_config.hpp>

namespace minder::server::sim {
namespace {

TEST(SimScenarios, SeededWithOneMasterAndNoOneInsideTheRobot) {
  for (const auto& name : kScenarios) {
    const World a = make_scenario(name, 7), b = make_scenario(name, 7), c = make_scenario(name, 8);
    EXPECT_EQ(std::count_if(a.people().begin(), a.people().end(), [](const Person& p) { return p.master; }), 1) << name;
    EXPECT_DOUBLE_EQ(a.people()[0].x, b.people()[0].x) << name;
    EXPECT_NE(a.people()[0].x, c.people()[0].x) << name;
    for (const auto& p : a.people()) EXPECT_GT(a.distance_to(p), 0.5) << name << " " << p.name;
  }
  const World f = make_scenario("follow", 1);
  EXPECT_TRUE(std::any_of(f.people().begin(), f.people().end(), [](const Person& p) { return !p.master && p.enter_s > 0; }));
  EXPECT_GE(make_scenario("crowd", 1).people().size(), 4u);
  EXPECT_THROW((void)make_scenario("party", 1), std::invalid_argument);
}

TEST(SimConfig, ParsesAndNamesBadKeys) {
  const auto c = parse_sim_config({{"scenario", "crowd"}, {"seed", 9}, {"fps", 15}, {"width", 640}, {"height", 480}});
  EXPECT_EQ(c.scenario, "crowd");
  EXPECT_EQ(c.seed, 9u);
  EXPECT_EQ(c.camera.seed, 9u);
  EXPECT_DOUBLE_EQ(c.camera.fps, 15.0);
  EXPECT_EQ(c.camera.camera.width, 640);
  auto key = [](const nlohmann::json& j) {
    try {
      (void)parse_sim_config(j);
    } catch (const ConfigError& e) {
      return e.key;
    }
    return std::string();
  };
  EXPECT_EQ(key({{"scenario", "party"}}), "sim.scenario");
  EXPECT_EQ(key({{"fps", 0}}), "sim.fps");
  EXPECT_EQ(key({{"seed", -1}}), "sim.seed");
  EXPECT_EQ(key({{"colour", "red"}}), "sim.colour");
}

}  // namespace
}  // namespace minder::server::sim
