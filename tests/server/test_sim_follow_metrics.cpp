// FollowMetrics' ground truth: which person a track's box shows, as the camera view draws them.
#include <gtest/gtest.h>

#include <minder/server/sim/follow_metrics.hpp>
#include <minder/server/sim/sim_frame_source.hpp>

namespace minder::server::sim {
namespace {

Person standing(std::string name, bool master, double x, double y, double height) {
  Person p;
  p.name = std::move(name);
  p.master = master;
  p.x = x, p.y = y, p.height_m = height;
  return p;
}

cv::Rect2f box_at(const Projection& f, float side) {
  return {static_cast<float>(f.u) - side / 2, static_cast<float>(f.v) - side / 2, side, side};
}

TEST(FollowMetrics, AFaceBehindANearerPersonIsInNoBox) {
  // The master 0.9 m in front of the robot, a taller stranger 3.4 m away just behind them: in
  // the view the master's head covers the stranger's face, a few pixels off the master's own.
  // Even a box centred exactly where the hidden face projects shows the master.
  const World w(WorldParams{}, Pose{0.8, 0.0, 0.0},
                {standing("master", true, 1.9, 0.0, 1.6), standing("stranger", false, 4.2, 0.05, 1.85)});
  const HeadPose head{0.0, 10.0};
  const CameraModel cam;
  const FollowMetrics metrics(cam);
  const auto master = project(w, head, 1.9, 0.0, face_centre_height(w.people()[0]), cam);
  const auto stranger = project(w, head, 4.2, 0.05, face_centre_height(w.people()[1]), cam);
  ASSERT_TRUE(master && stranger);
  const float side = static_cast<float>(kFaceCropM * kFaceBoxShareOfCrop * master->pixels_per_m);
  ASSERT_TRUE(silhouette(w.people()[0], *master).head.contains(cv::Point(static_cast<int>(stranger->u),
                                                                         static_cast<int>(stranger->v))));  // the premise
  EXPECT_EQ(metrics.person_in(w, head, box_at(*stranger, side)), 0u);
  EXPECT_EQ(metrics.person_in(w, head, box_at(*master, side)), 0u);
}

TEST(FollowMetrics, AVisibleFaceIsItsOwnPerson) {
  // The same stranger a step to the side is in plain view: a box on their face is theirs.
  const World w(WorldParams{}, Pose{0.8, 0.0, 0.0},
                {standing("master", true, 1.9, 0.0, 1.75), standing("stranger", false, 4.2, 1.0, 1.8)});
  const HeadPose head{0.0, 10.0};
  const CameraModel cam;
  const FollowMetrics metrics(cam);
  const auto stranger = project(w, head, 4.2, 1.0, face_centre_height(w.people()[1]), cam);
  ASSERT_TRUE(stranger && stranger->inside(cam));
  const float side = static_cast<float>(kFaceCropM * kFaceBoxShareOfCrop * stranger->pixels_per_m);
  EXPECT_EQ(metrics.person_in(w, head, box_at(*stranger, side)), 1u);
}

TEST(FollowMetrics, TheMasterIsInViewOnceTheWholeFaceIs) {
  // The master 1.25 m away, 23° to the left with the head straight: the face's centre projects
  // into the image but half the face is cut off by its edge, where no detector finds it. The
  // time to the first identity counts from the frame that shows the whole face (head turned).
  World w(WorldParams{}, Pose{0.8, 0.0, 0.0}, {standing("master", true, 0.8 + 1.15, 0.49, 1.7)});
  const CameraModel cam;
  FollowMetrics metrics(cam);
  const HeadPose straight{0.0, 10.0}, turned{-10.0, 10.0};  // pan + = right
  const auto cut = project(w, straight, w.people()[0].x, w.people()[0].y, face_centre_height(w.people()[0]), cam);
  ASSERT_TRUE(cut && cut->inside(cam));  // the premise: the centre is in the image
  const nlohmann::json no_target = {{"target_track", nullptr}};
  w.step(0.05, 0.0, 0.0);
  metrics.observe(w, straight, core::FrameResult{}, no_target, 0.05);
  w.step(0.05, 0.0, 0.0);
  const auto whole = project(w, turned, w.people()[0].x, w.people()[0].y, face_centre_height(w.people()[0]), cam);
  ASSERT_TRUE(whole);
  core::FrameResult seen;
  core::Track t;
  t.box = box_at(*whole, static_cast<float>(kFaceCropM * kFaceBoxShareOfCrop * whole->pixels_per_m));
  t.state = core::TrackState::confirmed;
  t.identity.role = core::Role::master;
  seen.tracks.push_back(t);
  metrics.observe(w, turned, seen, no_target, 0.05);
  EXPECT_DOUBLE_EQ(metrics.summary(0, 0)["time_to_first_identity_ms"].get<double>(), 0.0);
}

}  // namespace
}  // namespace minder::server::sim
