// The master walks away and never looks back (scenario `behind`): past its first seconds the
// robot sees the master's back, and a stranger crosses between them. Following the laser person
// that carries the master's identity, the robot keeps following the master — target lost at most
// 5 % of the run, never anyone else, no contact; following faces only, it loses the master for
// most of the run.
#include <gtest/gtest.h>

#include <minder/eval/follow_run.hpp>

namespace minder::server::sim {
namespace {

FollowRunResult run_behind(bool follow_person) {
  FollowRunParams p;
  p.scenario = "behind";
  p.seed = 1;
  p.duration_s = 30.0;
  p.config_patch = {{"attention", {{"enabled", false}}}, {"control", {{"follow_person", follow_person}}}};
  return run_follow(p);
}

TEST(SimFollowBehind, TheRobotFollowsTheMastersBackByLaser) {
  const FollowRunResult r = run_behind(true);
  const auto& s = r.summary;
  ASSERT_NE(s["time_to_first_identity_ms"], nullptr) << s.dump();
  EXPECT_LT(s["master_facing_share"].get<double>(), 0.5) << "the master must mostly turn away; " << s.dump();
  EXPECT_LE(s["target_lost_s"].get<double>(), 0.05 * s["duration_s"].get<double>()) << s.dump();
  EXPECT_EQ(s["followed_wrong_person_s"].get<double>(), 0.0) << s.dump();
  EXPECT_EQ(s["collisions"].get<int>(), 0) << s.dump();
}

TEST(SimFollowBehind, FollowingFacesOnlyLosesTheMaster) {
  const FollowRunResult r = run_behind(false);
  const auto& s = r.summary;
  EXPECT_GT(s["target_lost_s"].get<double>(), 0.5 * s["duration_s"].get<double>()) << s.dump();
  EXPECT_EQ(s["followed_wrong_person_s"].get<double>(), 0.0) << s.dump();
}

}  // namespace
}  // namespace minder::server::sim
