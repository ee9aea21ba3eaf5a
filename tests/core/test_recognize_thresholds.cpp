#include <minder/core/recognize/recognizer.hpp>

#include <gtest/gtest.h>

#include <random>

namespace {

namespace rec = minder::core::recognize;

TEST(BalancedThreshold, SitsInTheGapBetweenGenuineAndStrangers) {
  EXPECT_DOUBLE_EQ(rec::balanced_threshold({1, 2, 3}, {5, 6}, 1.0), 4.0);
}

TEST(BalancedThreshold, StrangerCostMovesItTowardGenuine) {
  // Overlap: a stranger at 2.5 among the genuine. Cheap strangers: accept it; dear: reject.
  const double cheap = rec::balanced_threshold({1, 2, 3, 4}, {2.5, 6, 7}, 0.1);
  const double dear = rec::balanced_threshold({1, 2, 3, 4}, {2.5, 6, 7}, 10.0);
  EXPECT_GT(cheap, 4.0);
  EXPECT_LT(dear, 2.5);
}

// Tight clusters far apart: calibration from enrolment alone must accept fresh samples of an
// enrolled class and reject a class never enrolled.
TEST(CalibrateThresholds, AcceptsEnrolledRejectsUnseenClass) {
  std::mt19937 rng(3);
  cv::theRNG().state = 3;
  std::vector<cv::Mat> bases;
  for (int c = 0; c < 6; ++c) {
    cv::Mat b(20, 20, CV_32F);
    cv::randu(b, 30, 225);
    bases.push_back(b);
  }
  auto sample = [&](int c) {
    cv::Mat n(20, 20, CV_32F), f;
    cv::randn(n, 0, 6);
    cv::Mat(bases[static_cast<std::size_t>(c)] + n).convertTo(f, CV_8U);
    return f;
  };
  std::vector<rec::LabelledFace> train;
  for (int c = 0; c < 5; ++c)
    for (int m = 0; m < 5; ++m) train.push_back({sample(c), c});
  rec::RecognizerParams p;
  p.normalize.size = {20, 20};
  p.dcv.features = rec::FeatureKind::pixels;
  const auto model = rec::Recognizer::train(p, train);
  ASSERT_EQ(model->thresholds().size(), 5u);
  for (const auto& [label, t] : model->thresholds()) EXPECT_GT(t, 0.0) << label;
  int accepted = 0, rejected = 0;
  for (int c = 0; c < 5; ++c)
    for (int m = 0; m < 4; ++m) accepted += model->predict(sample(c)).label == c ? 1 : 0;
  for (int m = 0; m < 20; ++m) rejected += model->predict(sample(5)).label ? 0 : 1;
  EXPECT_GE(accepted, 18);
  EXPECT_GE(rejected, 18);
}

TEST(CalibrateThresholds, NeedsAClassWithTwoSamples) {
  rec::RecognizerParams p;
  p.normalize.size = {8, 8};
  p.dcv.features = rec::FeatureKind::pixels;
  std::vector<rec::LabelledFace> one_each{{cv::Mat(8, 8, CV_8U, cv::Scalar(10)), 1},
                                          {cv::Mat(8, 8, CV_8U, cv::Scalar(200)), 2}};
  EXPECT_THROW((void)rec::calibrate_thresholds(p, one_each, 1.0), std::invalid_argument);
}

}  // namespace
