#include <minder/core/track/assignment.hpp>
#include <minder/core/track/cues.hpp>

#include <gtest/gtest.h>

#include <vector>

namespace {

namespace track = minder::core::track;

TEST(Bhattacharyya, IdenticalHistogramsGiveOne) {
  const std::vector<float> p{1, 2, 3, 4};
  EXPECT_NEAR(track::bhattacharyya(p, p), 1.0, 1e-9);
  const std::vector<float> scaled{2, 4, 6, 8};  // normalised first: same distribution
  EXPECT_NEAR(track::bhattacharyya(p, scaled), 1.0, 1e-9);
}

TEST(Bhattacharyya, DisjointHistogramsGiveZero) {
  const std::vector<float> p{1, 1, 0, 0};
  const std::vector<float> q{0, 0, 5, 2};
  EXPECT_DOUBLE_EQ(track::bhattacharyya(p, q), 0.0);
}

TEST(Bhattacharyya, PartialOverlapIsTheSumOfRootProducts) {
  const std::vector<float> p{0.5f, 0.5f, 0.f};
  const std::vector<float> q{0.f, 0.5f, 0.5f};
  EXPECT_NEAR(track::bhattacharyya(p, q), 0.5, 1e-7);
}

TEST(Bhattacharyya, RejectsDifferentLengthsAndEmptyMass) {
  const std::vector<float> p{1, 2};
  const std::vector<float> q{1, 2, 3};
  EXPECT_THROW((void)track::bhattacharyya(p, q), std::invalid_argument);
  const std::vector<float> zero{0, 0};
  EXPECT_DOUBLE_EQ(track::bhattacharyya(p, zero), 0.0);
}

TEST(MotionCue, Eq28DeceleratingBranch) {
  // dis <= adis: 0.25 * 2/4 + 0.2 * 0.5 + 0.6 = 0.825
  EXPECT_NEAR(track::motion_likelihood({2.0, 4.0, 0.5}), 0.825, 1e-12);
  // adis = 0: stationary, ratio 0: 0.2 * 1 + 0.6
  EXPECT_NEAR(track::motion_likelihood({0.0, 0.0, 1.0}), 0.8, 1e-12);
}

TEST(MotionCue, Eq28AcceleratingBranch) {
  // dis > adis: 0.35 * 6/4 + 0.2 * 0.25 + 0.2 = 0.775
  EXPECT_NEAR(track::motion_likelihood({6.0, 4.0, 0.25}), 0.775, 1e-12);
}

TEST(MotionCue, OrientationBinsSplitMinus90To90InFour) {
  const cv::Point2d o(0, 0);
  EXPECT_EQ(track::orientation_bin(o, {1, -2}), 0);   // -63.4 deg
  EXPECT_EQ(track::orientation_bin(o, {2, -1}), 1);   // -26.6 deg
  EXPECT_EQ(track::orientation_bin(o, {2, 1}), 2);    // 26.6 deg
  EXPECT_EQ(track::orientation_bin(o, {1, 2}), 3);    // 63.4 deg
  EXPECT_EQ(track::orientation_bin(o, {-2, -1}), 2);  // atan folds the left half: 26.6 deg
  EXPECT_EQ(track::orientation_bin(o, {0, 5}), 3);    // +90
  EXPECT_EQ(track::orientation_bin(o, {0, -5}), 0);   // -90
}

TEST(MotionCue, TermsFromAHandComputedHistory) {
  // Past centres (0,0), (2,0), (4,0): mean (2,0). Orientations recorded on push:
  // (2,0) vs mean (0,0): 0 deg -> bin 2; (4,0) vs mean (1,0): 0 deg -> bin 2.
  track::CentreHistory h(20);
  h.push({0, 0});
  h.push({2, 0});
  h.push({4, 0});
  ASSERT_EQ(h.orientations().size(), 2u);
  EXPECT_EQ(h.orientations()[0], 2);
  EXPECT_EQ(h.orientations()[1], 2);

  // Candidate (6,0): dis = 4, adis = (6 + 4 + 2) / 3 = 4, bin 2 -> vote 2/2 = 1.
  const auto m = track::motion_terms(h, {6, 0});
  EXPECT_NEAR(m.dis, 4.0, 1e-12);
  EXPECT_NEAR(m.adis, 4.0, 1e-12);
  EXPECT_NEAR(m.vote, 1.0, 1e-12);
  EXPECT_NEAR(track::motion_cue(h, {6, 0}), 1.0, 1e-12);  // 0.25 + 0.2 + 0.6 = 1.05, clamped

  // Candidate (2,3): dis = 3, adis = (sqrt(13) + 3 + sqrt(13)) / 3, bin 3 (90 deg) -> vote 0.
  const auto up = track::motion_terms(h, {2, 3});
  const double adis = (2 * std::sqrt(13.0) + 3.0) / 3.0;
  EXPECT_NEAR(up.dis, 3.0, 1e-12);
  EXPECT_NEAR(up.adis, adis, 1e-12);
  EXPECT_NEAR(up.vote, 0.0, 1e-12);
  EXPECT_NEAR(track::motion_cue(h, {2, 3}), 0.25 * 3.0 / adis + 0.6, 1e-12);
}

// A face moving right and a little up: every recorded orientation is a few degrees above
// horizontal (negative: image y points down), in bin 1, next to bin 2's edge at 0 degrees.
TEST(MotionCue, CentredVoteHasNoBinEdgeAtHorizontal) {
  track::CentreHistory h(20);
  for (int k = 0; k < 6; ++k) h.push({2.0 * k, -0.1 * k});
  for (const double a : h.angles()) EXPECT_LT(a, 0.0);
  const cv::Point2d mean = h.mean();
  const cv::Point2d up = mean + cv::Point2d(4, -0.7);   // 10 degrees above horizontal
  const cv::Point2d down = mean + cv::Point2d(4, 0.7);  // 10 degrees below
  // The paper's bins: only the candidate on the history's side of the edge gets the vote, so
  // the filter is pulled upward, and its upward estimates keep the history on that side.
  EXPECT_NEAR(track::motion_terms(h, up, track::OrientationVote::bins).vote, 1.0, 1e-12);
  EXPECT_NEAR(track::motion_terms(h, down, track::OrientationVote::bins).vote, 0.0, 1e-12);
  // Centred: both are within 22.5 degrees of every past orientation.
  EXPECT_NEAR(track::motion_terms(h, up, track::OrientationVote::centred).vote, 1.0, 1e-12);
  EXPECT_NEAR(track::motion_terms(h, down, track::OrientationVote::centred).vote, 1.0, 1e-12);
  // 25 degrees below horizontal is outside the window of orientations a few degrees above it.
  EXPECT_NEAR(track::motion_terms(h, mean + cv::Point2d(3, 1.4), track::OrientationVote::centred).vote, 0.0, 1e-12);
}

TEST(MotionCue, CentredVoteTakesOrientationsModulo180) {
  track::CentreHistory h(20);
  for (int k = 0; k < 4; ++k) h.push({0.01 * k, 3.0 * k});  // straight down: about +89.8 degrees
  // Straight up from the mean is -90 degrees, the same line of motion.
  EXPECT_NEAR(track::motion_terms(h, h.mean() + cv::Point2d(0, -5), track::OrientationVote::centred).vote, 1.0, 1e-12);
}

TEST(MotionCue, HistoryKeepsTheLastNum) {
  track::CentreHistory h(3);
  for (int i = 0; i < 10; ++i) h.push({double(i), 0});
  EXPECT_EQ(h.size(), 3u);
  EXPECT_EQ(h.orientations().size(), 3u);
  EXPECT_EQ(h.angles().size(), 3u);
  EXPECT_DOUBLE_EQ(h.mean().x, 8.0);
}

TEST(MotionCue, EmptyHistoryHasNoEvidence) {
  const track::CentreHistory h;
  EXPECT_DOUBLE_EQ(track::motion_cue(h, {5, 5}), 1.0);
}

TEST(CombineCues, Eq29WithBetaOneMinusAlphaIsConvex) {
  // alpha = 0.3, beta = 0.7: 0.49 Mc + 0.21 Me + 0.3 Mv
  EXPECT_NEAR(track::combine_cues(1.0, 0.0, 0.0, 0.3), 0.49, 1e-12);
  EXPECT_NEAR(track::combine_cues(0.0, 1.0, 0.0, 0.3), 0.21, 1e-12);
  EXPECT_NEAR(track::combine_cues(0.0, 0.0, 1.0, 0.3), 0.3, 1e-12);
  EXPECT_NEAR(track::combine_cues(1.0, 1.0, 1.0, 0.7), 1.0, 1e-12);
}

TEST(Assignment, GlobalBeatsGreedy) {
  // Greedy takes (0,0) at cost 1 and leaves row 1 with 10: total 11. Optimal: 2 + 2 = 4.
  const std::vector<std::vector<double>> cost{{1, 2}, {2, 10}};
  const auto m = track::assign(cost, 100);
  ASSERT_TRUE(m[0] && m[1]);
  EXPECT_EQ(*m[0], 1);
  EXPECT_EQ(*m[1], 0);
}

TEST(Assignment, GatedPairsAreNeverAssigned) {
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<std::vector<double>> cost{{inf, 0.5, inf}, {inf, 0.4, inf}};
  const auto m = track::assign(cost, 1.0);
  EXPECT_FALSE(m[0]);
  ASSERT_TRUE(m[1]);
  EXPECT_EQ(*m[1], 1);
  const auto tall = track::assign({{0.1}, {0.2}, {5.0}}, 1.0);  // more rows than columns
  ASSERT_TRUE(tall[0]);
  EXPECT_FALSE(tall[1]);
  EXPECT_FALSE(tall[2]);
}

}  // namespace

namespace {

TEST(Assignment, AllPairsGatedWithAnUnboundedMaxCostTerminates) {
  const double inf = std::numeric_limits<double>::infinity();
  const auto m = minder::core::track::assign({{inf, inf}, {inf, 0.3}}, std::numeric_limits<double>::max());
  EXPECT_FALSE(m[0]);
  ASSERT_TRUE(m[1]);
  EXPECT_EQ(*m[1], 1);
}

}  // namespace
