#include <minder/eval/track/metrics.hpp>

#include <gtest/gtest.h>

namespace {

namespace track = minder::core::track;
using minder::core::Track;
using minder::core::TrackState;

Track reported(int id, cv::Rect2f box) {
  Track t;
  t.id = id;
  t.box = box;
  t.state = TrackState::confirmed;
  return t;
}

TEST(CardinalityScore, SortsFalseReportsIntoDuplicateOffAndGhost) {
  track::CardinalityScore score;
  const std::vector<track::GroundTruthFace> gt{{0, {100, 100, 50, 50}, true}};
  score.add(gt, {reported(1, {100, 100, 50, 50}),   // the face
                 reported(2, {102, 101, 50, 50}),   // a second track on it
                 reported(3, {130, 100, 50, 50}),   // beside it, IoU 0.25
                 reported(4, {300, 300, 50, 50})});  // nowhere near a face
  const auto r = score.result();
  EXPECT_EQ(r.A_prime, 1);
  EXPECT_EQ(r.R_prime, 3);
  EXPECT_EQ(r.R_prime_duplicate, 1);
  EXPECT_EQ(r.R_prime_off, 1);
  EXPECT_EQ(r.R_prime_ghost, 1);
}

TEST(CardinalityScore, CountsEachFaceOnItsOwn) {
  track::CardinalityScore score;
  const cv::Rect2f a{0, 0, 40, 40}, b{200, 0, 40, 40};
  score.add({{0, a, true}, {1, b, true}}, {reported(1, a)});
  score.add({{0, a, true}, {1, b, true}}, {reported(2, a), reported(3, b)});
  score.add({{0, a, true}, {1, b, false}}, {reported(2, a)});
  const auto r = score.result();
  ASSERT_EQ(r.faces.size(), 2u);
  EXPECT_EQ(r.faces.at(0).visible, 3);
  EXPECT_EQ(r.faces.at(0).matched, 3);
  EXPECT_EQ(r.faces.at(0).id_switches, 1);
  EXPECT_EQ(r.faces.at(1).visible, 2);
  EXPECT_EQ(r.faces.at(1).matched, 1);
  EXPECT_EQ(r.faces.at(1).id_switches, 0);
  EXPECT_EQ(r.id_switches, 1);
}

}  // namespace

namespace {

// Face 1 passes in front of face 0. While face 0 is hidden, the front face's track 2 overlaps
// face 0 (IoU 0.54) better than face 0's own coasting track 1 does (0.25), and track 1 overlaps
// face 1 (0.54): trading the two would pair every track, but face 1 is seen and track 2 is its.
TEST(CardinalityScore, AHiddenFaceNeverTakesTheTrackOfTheFaceInFront) {
  track::CardinalityScore score;
  const cv::Rect2f f0{100, 100, 50, 50}, f1{115, 100, 50, 50}, away{300, 100, 50, 50};
  score.add({{0, f0, true}, {1, away, true}}, {reported(1, f0), reported(2, away)});
  score.add({{0, f0, false}, {1, f1, true}}, {reported(1, {130, 100, 50, 50}), reported(2, f1)});
  score.add({{0, f0, true}, {1, away, true}}, {reported(1, f0), reported(2, away)});
  const auto r = score.result();
  EXPECT_EQ(r.id_switches, 0) << "face 0 kept track 1 and face 1 track 2 through the crossing";
  EXPECT_EQ(r.A_prime, 5);
  EXPECT_EQ(r.R_prime, 1) << "track 1, off the hidden face, is a false report on that frame";
}

TEST(CardinalityScore, AFaceKeepsItsTrackWhileItStillOverlaps) {
  // Face 1 in front of hidden face 0: both tracks overlap face 1 at IoU >= 0.5, and on the middle
  // frame track 1 (face 0's, coasting behind) overlaps it a little better than track 2.
  track::CardinalityScore score;
  const cv::Rect2f f0{100, 100, 50, 50}, f1{104, 100, 50, 50}, away{300, 100, 50, 50};
  score.add({{0, away, true}, {1, f1, true}}, {reported(1, away), reported(2, f1)});
  score.add({{0, f0, false}, {1, f1, true}}, {reported(1, {103, 100, 50, 50}), reported(2, {112, 100, 50, 50})});
  score.add({{0, away, true}, {1, f1, true}}, {reported(1, away), reported(2, f1)});
  const auto r = score.result();
  EXPECT_EQ(r.id_switches, 0) << "face 1 keeps track 2, which still overlaps it";
  EXPECT_EQ(r.A_prime, 5);
  EXPECT_EQ(r.R_prime, 0) << "track 1 on the hidden face it follows is no false report";
}

TEST(CardinalityScore, ASwapThroughACrossingIsCounted) {
  track::CardinalityScore score;
  const cv::Rect2f left{0, 0, 40, 40}, right{200, 0, 40, 40};
  score.add({{0, left, true}, {1, right, true}}, {reported(1, left), reported(2, right)});
  score.add({{0, right, true}, {1, left, true}}, {reported(1, left), reported(2, right)});
  EXPECT_EQ(score.result().id_switches, 2);
}

}  // namespace
