// A short closed-loop run of the whole system on the simulated robot: rendered camera, the
// production perception pipeline (detection, tracking, recognition of the auto-enrolled master),
// the ControlLoop and the serial drivers over the device simulators, in lockstep with the world.
// Seconds of simulated time: the robot must have named the master, spend the run's last seconds
// within paper 1's 60–120 cm band, never touch anything and never follow anyone else; in a crowd, find the master
// among other faces and follow nobody else.
#include <gtest/gtest.h>

#include <minder/eval/follow_run.hpp>

namespace minder::server::sim {
namespace {

TEST(SimFollowRun, EndsInTheBandWithoutCollisions) {
  // The master walks, so one instant's distance is a sample of the controller's lag; the band is
  // held when the robot spends most of the run's last seconds inside it and never gets too close.
  constexpr double settled_from_s = 7.0;
  FollowRunParams p;
  p.scenario = "follow";
  p.seed = 2;
  p.duration_s = 10.0;
  p.config_patch = {{"attention", {{"enabled", false}}}};
  int frames = 0;
  int in_band = 0;
  double closest = 1e9;
  p.on_frame = [&](const World& w, const core::FrameResult&, const nlohmann::json&,
                   const std::vector<std::optional<std::size_t>>&) {
    if (w.time() < settled_from_s) return;
    const auto& people = w.people();
    const auto master = std::find_if(people.begin(), people.end(), [](const Person& q) { return q.master; });
    ASSERT_NE(master, people.end());
    const double d = w.distance_to(*master);
    ++frames;
    in_band += d >= 0.6 && d <= 1.2 ? 1 : 0;
    closest = std::min(closest, d);
  };
  const FollowRunResult r = run_follow(p);
  ASSERT_TRUE(r.world);
  ASSERT_GT(frames, 0);
  RecordProperty("in_band_frames", in_band);
  RecordProperty("settled_frames", frames);
  RecordProperty("closest_cm", static_cast<int>(closest * 100));
  EXPECT_GE(static_cast<double>(in_band) / frames, 0.8) << in_band << " of " << frames << " frames; " << r.summary.dump();
  EXPECT_GE(closest, 0.6) << "closest " << closest << " m; " << r.summary.dump();
  EXPECT_EQ(r.world->collisions(), 0u) << r.summary.dump();
  EXPECT_NE(r.summary["time_to_first_identity_ms"], nullptr) << r.summary.dump();
  EXPECT_EQ(r.summary["followed_wrong_person_s"].get<double>(), 0.0) << r.summary.dump();
}

TEST(SimFollowRun, CrowdFindsTheMasterPastOtherFacesAndFollowsNobodyElse) {
  // Seed 3: the first face the search sweep meets is a guest's. Staring at it (acquiring, the
  // head still) the robot never found the master; the sweep must go on past faces judged not
  // to be the master, and the passer-by crossing at ~9 s must never be followed.
  FollowRunParams p;
  p.scenario = "crowd";
  p.seed = 3;
  p.duration_s = 16.0;
  p.config_patch = {{"attention", {{"enabled", false}}}};
  const FollowRunResult r = run_follow(p);
  EXPECT_NE(r.summary["time_to_first_identity_ms"], nullptr) << r.summary.dump();
  EXPECT_EQ(r.summary["followed_wrong_person_s"].get<double>(), 0.0) << r.summary.dump();
  EXPECT_EQ(r.summary["collisions"].get<int>(), 0) << r.summary.dump();
}

}  // namespace
}  // namespace minder::server::sim
