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

}  // namespace
}  // namespace minder::server::sim
