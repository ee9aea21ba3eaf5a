// A short closed-loop run of the whole system on the simulated robot: rendered camera, the
// production perception pipeline (detection, tracking, recognition of the auto-enrolled master),
// the ControlLoop and the serial drivers over the device simulators, in lockstep with the world.
// Seconds of simulated time: the robot must have named the master, spend the run's last seconds
// within Fahn & Wang's 60–120 cm band or trailing it while it catches up, never touch anything and never follow anyone else; in a crowd, find the master
// among other faces and follow nobody else.
#include <gtest/gtest.h>

#include <minder/eval/follow_run.hpp>

namespace minder::server::sim {
namespace {

TEST(SimFollowRun, FollowsTheWalkingMasterNearTheBandWithoutCollisions) {
  // The master walks, so one instant's distance is a sample of the controller's lag. The closed
  // loop is not bit-reproducible (the device links run in real time beside the lockstep world),
  // and some runs lose the master's track for up to about a second, after which the robot trails
  // while it catches up. So over the run's last seconds the robot must follow the master on most
  // frames, stay within the band or trail it by at most a quarter of its upper edge, never get
  // closer than the band, and the time without the master is bounded.
  constexpr double settled_from_s = 7.0;
  constexpr double band_min_m = 0.6, band_max_m = 1.2, trailing_max_m = 1.25 * band_max_m;
  FollowRunParams p;
  p.scenario = "follow";
  p.seed = 2;
  p.duration_s = 10.0;
  p.config_patch = {{"attention", {{"enabled", false}}}};
  int frames = 0;
  int following = 0;
  int near = 0;
  double closest = 1e9;
  p.on_frame = [&](const World& w, const core::FrameResult& r, const nlohmann::json& decision,
                   const std::vector<std::optional<std::size_t>>& who, const nlohmann::json&) {
    if (w.time() < settled_from_s) return;
    const auto& people = w.people();
    const auto master = std::find_if(people.begin(), people.end(), [](const Person& q) { return q.master; });
    ASSERT_NE(master, people.end());
    const auto master_index = static_cast<std::size_t>(master - people.begin());
    bool follows_master = false;
    if (decision.contains("target_track") && decision["target_track"].is_number_integer())
      for (std::size_t i = 0; i < r.tracks.size(); ++i)
        follows_master = follows_master || (r.tracks[i].id == decision["target_track"].get<int>() && who[i] == master_index);
    const double d = w.distance_to(*master);
    ++frames;
    following += follows_master ? 1 : 0;
    near += d >= band_min_m && d <= trailing_max_m ? 1 : 0;
    closest = std::min(closest, d);
  };
  const FollowRunResult r = run_follow(p);
  ASSERT_TRUE(r.world);
  ASSERT_GT(frames, 0);
  RecordProperty("near_frames", near);
  RecordProperty("following_frames", following);
  RecordProperty("settled_frames", frames);
  RecordProperty("closest_cm", static_cast<int>(closest * 100));
  RecordProperty("lost_ms", static_cast<int>(r.summary["target_lost_s"].get<double>() * 1000));
  EXPECT_GE(static_cast<double>(following) / frames, 0.5) << following << " of " << frames << " frames; " << r.summary.dump();
  EXPECT_GE(static_cast<double>(near) / frames, 0.8) << near << " of " << frames << " frames; " << r.summary.dump();
  EXPECT_LE(r.summary["target_lost_s"].get<double>(), 2.0) << r.summary.dump();
  EXPECT_GE(closest, band_min_m) << "closest " << closest << " m; " << r.summary.dump();
  EXPECT_EQ(r.world->collisions(), 0u) << r.summary.dump();
  EXPECT_NE(r.summary["time_to_first_identity_ms"], nullptr) << r.summary.dump();
  EXPECT_EQ(r.summary["followed_wrong_person_s"].get<double>(), 0.0) << r.summary.dump();
}

TEST(SimFollowRun, CrowdFindsTheMasterPastOtherFacesAndFollowsNobodyElse) {
  // Seed 3: the first face the search sweep meets is a guest's. Staring at it (acquiring, the
  // head still) the robot never found the master; the sweep must go on past faces judged not
  // to be the master, and the passer-by crossing at ~9 s must never be followed. The sweep
  // starts away from the master: out to one pan limit and back across to the master's side,
  // with an identity vote at each guest's face on the way, takes up to about 20 s.
  FollowRunParams p;
  p.scenario = "crowd";
  p.seed = 3;
  p.duration_s = 24.0;
  p.config_patch = {{"attention", {{"enabled", false}}}};
  const FollowRunResult r = run_follow(p);
  EXPECT_NE(r.summary["time_to_first_identity_ms"], nullptr) << r.summary.dump();
  EXPECT_EQ(r.summary["followed_wrong_person_s"].get<double>(), 0.0) << r.summary.dump();
  EXPECT_EQ(r.summary["collisions"].get<int>(), 0) << r.summary.dump();
}

}  // namespace
}  // namespace minder::server::sim
