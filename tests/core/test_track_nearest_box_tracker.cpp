// The naive baseline's association: nearest previous box within the gate keeps its id, anything
// else is a new id, and a frame without the face forgets it.
#include <minder/eval/track/nearest_box_tracker.hpp>

#include <gtest/gtest.h>

using namespace minder::core;

namespace {
Detection at(float x, float y, float w = 40.f) { return {{x, y, w, w}, 0.9f}; }
}  // namespace

TEST(NearestBoxTracker, KeepsTheIdOfTheNearestBoxWithinTheGate) {
  track::NearestBoxTracker t(1.0);
  const auto a = t.update({at(10, 10), at(200, 10)});
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(a[0].id, 1);
  EXPECT_EQ(a[1].id, 2);
  EXPECT_EQ(a[0].state, TrackState::confirmed);
  // Both moved by 20 px (half a width) and were listed the other way round.
  const auto b = t.update({at(220, 10), at(30, 10)});
  EXPECT_EQ(b[0].id, 2);
  EXPECT_EQ(b[1].id, 1);
  EXPECT_EQ(b[0].box, (cv::Rect2f(220, 10, 40, 40)));
}

TEST(NearestBoxTracker, AJumpBeyondTheGateIsANewFace) {
  track::NearestBoxTracker t(1.0);
  (void)t.update({at(10, 10)});
  const auto b = t.update({at(100, 10)});  // 90 px > 1 width
  ASSERT_EQ(b.size(), 1u);
  EXPECT_EQ(b[0].id, 2);
}

TEST(NearestBoxTracker, TwoDetectionsNeverShareAnId) {
  track::NearestBoxTracker t(2.0);
  (void)t.update({at(10, 10)});
  const auto b = t.update({at(20, 10), at(0, 10)});
  ASSERT_EQ(b.size(), 2u);
  EXPECT_NE(b[0].id, b[1].id);
  EXPECT_TRUE(b[0].id == 1 || b[1].id == 1);
}

TEST(NearestBoxTracker, AMissedFrameForgetsTheFace) {
  track::NearestBoxTracker t(1.0);
  (void)t.update({at(10, 10)});
  EXPECT_TRUE(t.update({}).empty());
  EXPECT_EQ(t.update({at(10, 10)})[0].id, 2);
}
