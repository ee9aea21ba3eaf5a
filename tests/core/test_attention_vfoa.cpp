// VFOA mapping: Afroze & Hoque's slope-angle formula against hand-computed values, several people
// looking at several objects, the robot as a target, and dwell events.
#include <minder/core/attention/dwell.hpp>
#include <minder/core/attention/vfoa.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace a = minder::core::attention;
using minder::core::AttentionEventKind;
using minder::core::AttentionEvent;
using minder::core::AttentionTarget;
using minder::core::PoseClass;

namespace {

constexpr double kDeg = 180.0 / CV_PI;

// Yaw that points a head at `from` toward `to` (plan view, metres).
double yaw_toward(cv::Point2d from, cv::Point2d to) {
  const cv::Point2d v = to - from;
  return std::atan2(v.x, -v.y) * kDeg;
}

a::SceneObject bearing_object(const std::string& id, double bearing, double width = 10.0) {
  a::SceneObject o;
  o.id = id;
  o.name = id;
  o.bearing_deg = bearing;
  o.azimuth_deg = bearing;
  o.azimuth_width_deg = width;
  return o;
}

}  // namespace

TEST(Slope, VerticalLinesHaveNone) {
  EXPECT_FALSE(a::slope({0.0, 1.0}));
  EXPECT_FALSE(a::slope({0.0, 0.0}));
  EXPECT_DOUBLE_EQ(*a::slope({2.0, 1.0}), 0.5);
  EXPECT_DOUBLE_EQ(*a::slope({-2.0, 1.0}), -0.5);
}

TEST(LineAngle, MatchesHandComputedValues) {
  EXPECT_NEAR(a::line_angle_deg(1.0, 0.0), 45.0, 1e-12);                     // tan = |1 / 1|
  EXPECT_NEAR(a::line_angle_deg(3.0, 1.0), std::atan(0.5) * kDeg, 1e-12);    // |2 / 4| -> 26.565
  EXPECT_NEAR(a::line_angle_deg(1.0, 3.0), std::atan(0.5) * kDeg, 1e-12);    // symmetric
  EXPECT_NEAR(a::line_angle_deg(2.0, -0.5), 90.0, 1e-12);                    // 1 + m1 m2 = 0
  EXPECT_NEAR(a::line_angle_deg(-1.0, 1.0), 90.0, 1e-12);
  EXPECT_NEAR(a::line_angle_deg(0.5, 0.5), 0.0, 1e-12);
}

TEST(LineAngle, HandlesInfiniteSlopes) {
  EXPECT_NEAR(a::line_angle_deg(std::nullopt, std::nullopt), 0.0, 1e-12);
  EXPECT_NEAR(a::line_angle_deg(std::nullopt, 0.0), 90.0, 1e-12);
  EXPECT_NEAR(a::line_angle_deg(std::nullopt, 1.0), 45.0, 1e-12);
  EXPECT_NEAR(a::line_angle_deg(-1.0, std::nullopt), 45.0, 1e-12);
  EXPECT_NEAR(a::line_angle_deg(std::sqrt(3.0), std::nullopt), 30.0, 1e-9);
  // Nearly vertical: continuous with the exact answer, no overflow.
  EXPECT_NEAR(a::line_angle_deg(1e12, std::nullopt), 0.0, 1e-6);
  EXPECT_NEAR(a::line_angle_deg(1e12, 1.0), 45.0, 1e-6);
}

TEST(Candidates, PlacesObjectsByAzimuthAndRange) {
  auto o = bearing_object("a", 30.0, 20.0);
  o.range_m = 2.0;
  auto unresolved = bearing_object("b", 0.0);
  unresolved.azimuth_deg.reset();
  const auto c = a::target_candidates({o, unresolved}, {});
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NEAR(c[0].position_m.x, 1.0, 1e-9);
  EXPECT_NEAR(c[0].position_m.y, std::sqrt(3.0), 1e-9);
  EXPECT_NEAR(c[0].half_width_m, 2.0 * std::tan(10.0 / kDeg), 1e-9);
}

TEST(Mapping, SeveralPeopleEachFindTheirObject) {
  const std::vector<a::SceneObject> objects{bearing_object("left", -30.0), bearing_object("middle", 0.0),
                                            bearing_object("right", 30.0), bearing_object("far-right", 55.0)};
  const a::VfoaParams params;
  const auto candidates = a::target_candidates(objects, params);
  const std::vector<cv::Point2d> people{{-0.6, 2.0}, {0.0, 1.6}, {0.7, 2.4}};
  for (const auto& head : people) {
    for (const auto& c : candidates) {
      const auto target = a::map_target({head, yaw_toward(head, c.position_m)}, candidates, params);
      ASSERT_TRUE(target) << c.id << " from " << head;
      EXPECT_EQ(target->object_id, c.id) << "from " << head;
      EXPECT_NEAR(target->angle_deg, 0.0, 1e-6);
    }
  }
}

TEST(Mapping, ThreeObjectsLeftFrontRight) {
  // Afroze & Hoque's setup: objects left, in front and right of a person facing the camera.
  const std::vector<a::SceneObject> objects{bearing_object("left", -35.0, 15.0), bearing_object("middle", 0.0, 15.0),
                                            bearing_object("right", 35.0, 15.0)};
  const auto candidates = a::target_candidates(objects, {});
  const cv::Point2d head(0.0, 1.8);
  const std::map<PoseClass, double> yaw{{PoseClass::left, -27.0}, {PoseClass::front, 0.0}, {PoseClass::right, 27.0}};
  for (const auto& [pose, y] : yaw) {
    const auto target = a::map_target({head, y}, candidates, {});
    ASSERT_TRUE(target);
    EXPECT_EQ(target->object_id, objects[static_cast<std::size_t>(a::three_object_index(pose))].id);
  }
}

TEST(Mapping, NoTargetBeyondTheAngleAndNothingBehind) {
  const auto candidates = a::target_candidates({bearing_object("only", 0.0, 5.0)}, {});
  a::VfoaParams params;
  params.robot_target = false;
  const cv::Point2d head(0.0, 2.0);
  EXPECT_FALSE(a::map_target({head, 40.0}, candidates, params));
  EXPECT_TRUE(a::map_target({head, 8.0}, candidates, params));
  // Looking away from the robot: the object lies on the same line but behind the head.
  EXPECT_FALSE(a::map_target({head, 180.0}, candidates, params));
}

TEST(Mapping, TheRobotWhenFacingTheCamera) {
  const cv::Point2d head(0.5, 2.0);
  const auto target = a::map_target({head, yaw_toward(head, {0.0, 0.0})}, {}, {});
  ASSERT_TRUE(target);
  EXPECT_EQ(target->object_id, a::kRobotId);
  a::VfoaParams off;
  off.robot_target = false;
  EXPECT_FALSE(a::map_target({head, yaw_toward(head, {0.0, 0.0})}, {}, off));
  // An object on the same line wins over the robot (Afroze & Hoque: front -> the middle object).
  const auto candidates = a::target_candidates({bearing_object("middle", 0.0)}, {});
  EXPECT_EQ(a::map_target({{0.0, 2.0}, 0.0}, candidates, {})->object_id, "middle");
}

TEST(Dwell, StartsAccumulatesAndEnds) {
  a::DwellTracker dwell;
  std::vector<AttentionEvent> ev;
  const AttentionTarget cup{"obj-1", "cup", 2.0}, book{"obj-2", "book", 1.0};
  EXPECT_EQ(dwell.update(1, cup, 10.0, ev), 0.0);
  EXPECT_EQ(dwell.update(2, book, 10.0, ev), 0.0);
  ASSERT_EQ(ev.size(), 2u);
  EXPECT_EQ(ev[0].kind, AttentionEventKind::start);
  EXPECT_NEAR(dwell.update(1, cup, 10.5, ev), 500.0, 1e-9);
  EXPECT_EQ(ev.size(), 2u);
  EXPECT_EQ(dwell.update(1, book, 11.0, ev), 0.0);  // switched: end cup, start book
  ASSERT_EQ(ev.size(), 4u);
  EXPECT_EQ(ev[2].kind, AttentionEventKind::end);
  EXPECT_EQ(ev[2].target.object_id, "obj-1");
  EXPECT_NEAR(ev[2].dwell_ms, 1000.0, 1e-9);
  EXPECT_EQ(ev[3].kind, AttentionEventKind::start);
  EXPECT_EQ(dwell.update(1, std::nullopt, 11.2, ev), 0.0);
  EXPECT_EQ(ev.back().kind, AttentionEventKind::end);
  dwell.retain({1}, 12.0, ev);  // track 2 is gone
  EXPECT_EQ(ev.back().kind, AttentionEventKind::end);
  EXPECT_EQ(ev.back().track_id, 2);
  EXPECT_NEAR(ev.back().dwell_ms, 2000.0, 1e-9);
}
