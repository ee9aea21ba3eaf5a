// The simulated room: differential-drive kinematics, range queries for the laser and sonar hooks,
// collisions, walking people, and the rendered camera view in which OpenCV's Haar detector finds
// the faces.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>

#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>

#include <minder/hardware/devices.hpp>
#include <minder/server/sim/sim_frame_source.hpp>
#include <minder/server/sim/world.hpp>

namespace minder::server::sim {
namespace {

World empty_room(Pose robot = {1.0, 0.0, 0.0}, std::vector<Person> people = {}) {
  WorldParams p;
  p.width_m = 4.0, p.depth_m = 5.0;
  return World(p, robot, std::move(people));
}

TEST(SimWorld, DifferentialDriveKinematics) {
  World w = empty_room();
  for (int i = 0; i < 10; ++i) w.step(0.1, 0.5, 0.5);  // 0.3 m/s for 1 s
  EXPECT_NEAR(w.robot().x, 1.3, 1e-9);
  EXPECT_NEAR(w.robot().y, 0.0, 1e-9);
  for (int i = 0; i < 10; ++i) w.step(0.1, -0.5, 0.5);  // in place, CCW
  EXPECT_GT(w.robot().heading_deg, 50.0);
  EXPECT_NEAR(w.robot().x, 1.3, 1e-9);
  EXPECT_NEAR(w.time(), 2.0, 1e-9);
}

TEST(SimWorld, RangesSeeWallsFurnitureAndPeople) {
  Person p;
  p.x = 3.0, p.y = 0.0;
  World w = empty_room({1.0, 0.0, 0.0}, {p});
  EXPECT_NEAR(*w.range(0.0), 3.0 - 0.2 - 1.0 - 0.2, 1e-9);  // person surface, from the robot's front
  EXPECT_NEAR(*w.range(180.0), 1.0 - 0.2, 1e-9);            // wall behind
  EXPECT_NEAR(*w.range(90.0), 2.0 - 0.2, 1e-9);             // side wall
  EXPECT_NEAR(w.distance_to(w.people()[0]), 1.6, 1e-9);
  EXPECT_NEAR(w.bearing_to(w.people()[0]), 0.0, 1e-9);
  WorldParams fp;
  fp.furniture.push_back({2.0, -0.5, 2.5, 0.5});
  World f(fp, {1.0, 0.0, 0.0}, {});
  EXPECT_NEAR(*f.range(0.0), 0.8, 1e-9);
}

TEST(SimWorld, BumpingIsCountedOnceAndStopsTheRobot) {
  World w = empty_room({4.5, 0.0, 0.0});
  for (int i = 0; i < 30; ++i) w.step(0.1, 0.5, 0.5);
  EXPECT_EQ(w.collisions(), 1u);
  EXPECT_LE(w.robot().x + 0.2, 5.0 + 0.03);
}

TEST(SimWorld, PeopleWalkTheirPathsAndPause) {
  Person p;
  p.x = 2.0, p.y = 0.0, p.speed_mps = 1.0;
  p.path = {{3.0, 0.0, 1.0}, {3.0, 1.0}};
  World w = empty_room({1.0, 0.0, 0.0}, {p});
  for (int i = 0; i < 10; ++i) w.step(0.1, 0, 0);
  EXPECT_NEAR(w.people()[0].x, 3.0, 1e-6);
  for (int i = 0; i < 5; ++i) w.step(0.1, 0, 0);  // pausing
  EXPECT_NEAR(w.people()[0].y, 0.0, 1e-6);
  for (int i = 0; i < 15; ++i) w.step(0.1, 0, 0);
  EXPECT_NEAR(w.people()[0].y, 1.0, 1e-6);
}

// The gap between a person's body and the robot's 40 × 40 cm footprint.
double gap_to_robot(const World& w, const Person& p) {
  const double h = w.params().robot_half_m;
  const auto& r = w.robot();
  return std::hypot(p.x - std::clamp(p.x, r.x - h, r.x + h), p.y - std::clamp(p.y, r.y - h, r.y + h)) - p.radius_m;
}

TEST(SimWorld, AWalkerWhoseWayPassesTheRobotStepsRoundIt) {
  Person p;
  p.x = 4.0, p.y = 0.05, p.speed_mps = 0.5;
  p.path = {{0.5, -0.05}};  // straight through the robot standing at x = 2
  World w = empty_room({2.0, 0.0, 0.0}, {p});
  double closest = 1e9;
  for (int i = 0; i < 400 && w.people()[0].next == 0; ++i) {
    w.step(0.05, 0, 0);
    closest = std::min(closest, gap_to_robot(w, w.people()[0]));
  }
  EXPECT_EQ(w.people()[0].next, 1u) << "the walker waits in front of the robot";
  EXPECT_NEAR(w.people()[0].x, 0.5, 1e-6);
  EXPECT_GE(closest, w.params().personal_space_m - 1e-9);
  EXPECT_EQ(w.collisions(), 0u);
}

TEST(SimWorld, AStandingPersonStepsBackFromTheRobot) {
  Person p;
  p.x = 2.0, p.y = 0.1, p.speed_mps = 0.5;  // stands: no path
  World w = empty_room({1.0, 0.0, 0.0}, {p});
  for (int i = 0; i < 80; ++i) w.step(0.05, 0.3, 0.3);  // 0.18 m/s toward them for 4 s
  EXPECT_EQ(w.collisions(), 0u);
  EXPECT_GT(w.people()[0].x, 2.4) << "the person stood their ground";
  EXPECT_GE(gap_to_robot(w, w.people()[0]), w.params().personal_space_m - 0.5 * 0.05);
}

TEST(SimWorld, AWaypointTheRobotStandsOnCountsAsReachedShortOfIt) {
  Person p;
  p.x = 3.0, p.y = 0.0, p.speed_mps = 0.5;
  p.path = {{1.0, 0.0}, {3.0, 1.0}};  // the robot's own position, then away
  World w = empty_room({1.0, 0.0, 0.0}, {p});
  for (int i = 0; i < 300 && w.people()[0].next < 2; ++i) w.step(0.05, 0, 0);
  EXPECT_EQ(w.people()[0].next, 2u);
  EXPECT_NEAR(w.people()[0].x, 3.0, 1e-6);
  EXPECT_NEAR(w.people()[0].y, 1.0, 1e-6);
}

TEST(SimWorld, WalkersPassOneAnotherWithoutWalkingThrough) {
  Person a, b;
  a.x = 2.0, a.y = 1.0, a.speed_mps = 0.5, a.path = {{4.5, 1.0}};
  b.x = 4.5, b.y = 1.02, b.speed_mps = 0.5, b.path = {{2.0, 1.02}};  // head on
  World w = empty_room({1.0, -1.5, 0.0}, {a, b});
  double closest = 1e9;
  for (int i = 0; i < 300 && (w.people()[0].next == 0 || w.people()[1].next == 0); ++i) {
    w.step(0.05, 0, 0);
    const auto& p = w.people()[0];
    const auto& q = w.people()[1];
    closest = std::min(closest, std::hypot(p.x - q.x, p.y - q.y) - p.radius_m - q.radius_m);
  }
  EXPECT_EQ(w.people()[0].next, 1u);
  EXPECT_EQ(w.people()[1].next, 1u);
  EXPECT_GE(closest, w.params().passing_m - 1e-9);
}

TEST(SimWorld, TheLaserSeesTwoLegsWhereTheSonarSeesABody) {
  Person p;
  p.x = 3.0, p.y = 0.0, p.walk_deg = 0.0;  // standing, turned away from the robot: legs side by side
  World w = empty_room({1.0, 0.0, 0.0}, {p});
  EXPECT_NEAR(*w.range(0.0), 1.6, 1e-9);
  // Straight ahead the laser passes between the legs to the far wall; a little off it hits a leg
  // at the leg's own radius in front of its axis.
  EXPECT_NEAR(*w.range(0.0, 5.6, World::Sees::legs), 5.0 - 1.0 - 0.2, 1e-9);
  const double leg_bearing = std::atan2(kLegSpreadM / 2.0, 2.0) * 180.0 / std::numbers::pi;
  EXPECT_NEAR(*w.range(leg_bearing, 5.6, World::Sees::legs), std::hypot(2.0, kLegSpreadM / 2.0) - kLegRadiusM - 0.2, 1e-9);
}

TEST(SimWorld, LegsSwingAlternatelyWhileWalkingAndComeTogetherStanding) {
  Person p;
  p.x = 2.0, p.y = 1.0, p.speed_mps = 0.6;
  p.path = {{2.0, -1.0}};  // along -y, then stands
  World w = empty_room({1.0, 0.0, 0.0}, {p});
  double most_ahead = 0.0, most_behind = 0.0;
  for (int i = 0; i < 30; ++i) {  // 1.8 m: more than a stride
    w.step(0.1, 0, 0);
    const auto legs = legs_of(w.people()[0]);
    const double along = -(legs[0].y - legs[1].y);  // leg 0 ahead of leg 1 in the walking direction
    most_ahead = std::max(most_ahead, along), most_behind = std::min(most_behind, along);
    EXPECT_NEAR(std::abs(legs[0].x - legs[1].x), kLegSpreadM, 1e-9);  // side by side across it
  }
  EXPECT_GT(most_ahead, kLegSwingM);
  EXPECT_LT(most_behind, -kLegSwingM);
  for (int i = 0; i < 10; ++i) w.step(0.1, 0, 0);
  const auto legs = legs_of(w.people()[0]);
  EXPECT_NEAR(legs[0].y, legs[1].y, 1e-9);
}

TEST(SimFrameSource, RendersFacesTheHaarDetectorFinds) {
  if (!std::filesystem::exists(kDefaultFaceDir)) GTEST_SKIP() << "no face photographs at " << kDefaultFaceDir;
  Person a, b;
  a.x = 2.4, a.y = 0.3, a.height_m = 1.7;
  b.x = 2.6, b.y = -0.4, b.height_m = 1.8;
  b.path = {{4.6, -0.4}};  // walking away: back of the head
  hw::Devices none(hw::DevicesConfig{});
  SimRobot robot(empty_room({1.0, 0.0, 0.0}, {a, b}), none);
  SimCameraParams cp;
  cp.camera = {640, 480, 48.8};
  SimFrameSource source(robot, cp);
  const auto frame = source.next();
  ASSERT_TRUE(frame);
  EXPECT_EQ(frame->image.cols, 640);
  EXPECT_GT(frame->t, 0.0);
  cv::CascadeClassifier cascade("/usr/share/opencv4/haarcascades/haarcascade_frontalface_alt2.xml");
  ASSERT_FALSE(cascade.empty());
  cv::Mat grey;
  cv::cvtColor(frame->image, grey, cv::COLOR_BGR2GRAY);
  std::vector<cv::Rect> faces;
  cascade.detectMultiScale(grey, faces, 1.1, 3, 0, cv::Size(20, 20));
  const auto pa = robot.project(a.x, a.y, a.height_m - 0.1, cp.camera);
  ASSERT_TRUE(pa && pa->inside(cp.camera));
  int near_a = 0;
  for (const auto& r : faces)
    near_a += std::hypot(r.x + r.width / 2.0 - pa->u, r.y + r.height / 2.0 - pa->v) < 20.0 ? 1 : 0;
  EXPECT_EQ(near_a, 1);
  EXPECT_EQ(faces.size(), 1u);  // the person walking away shows no face
}

}  // namespace
}  // namespace minder::server::sim
