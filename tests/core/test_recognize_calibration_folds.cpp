#include <minder/core/recognize/calibration_folds.hpp>
#include <minder/core/recognize/dcv.hpp>
#include <minder/core/recognize/recognizer.hpp>

#include <gtest/gtest.h>

#include <random>

namespace {

namespace rec = minder::core::recognize;

// Class c is a random pattern plus per-sample noise.
std::vector<rec::LabelledFace> make_faces(const std::vector<int>& per_class, cv::Size size, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<rec::LabelledFace> out;
  for (std::size_t c = 0; c < per_class.size(); ++c) {
    cv::Mat base(size, CV_32F);
    cv::theRNG().state = rng();
    cv::randu(base, 40, 215);
    for (int m = 0; m < per_class[c]; ++m) {
      cv::Mat n(size, CV_32F), face;
      cv::theRNG().state = rng();
      cv::randn(n, 0, 25);
      cv::Mat(base + n).convertTo(face, CV_8U);
      out.push_back({face, static_cast<int>(c) * 7 + 2});
    }
  }
  // Interleave the classes, as a gallery's insertion order would.
  std::shuffle(out.begin(), out.end(), rng);
  return out;
}

void expect_same(const std::vector<rec::HeldOutDistance>& derived, const std::vector<rec::HeldOutDistance>& retrained) {
  ASSERT_EQ(derived.size(), retrained.size());
  // Both are fold by fold, held-out samples in face order within a fold.
  for (std::size_t i = 0; i < derived.size(); ++i) {
    EXPECT_EQ(derived[i].label, retrained[i].label) << i;
    EXPECT_NEAR(derived[i].genuine, retrained[i].genuine, 1e-3 * (1 + retrained[i].genuine)) << i;
    ASSERT_EQ(derived[i].stranger.has_value(), retrained[i].stranger.has_value()) << i;
    if (!retrained[i].stranger) continue;
    EXPECT_EQ(derived[i].stranger->label, retrained[i].stranger->label) << i;
    EXPECT_NEAR(derived[i].stranger->distance, retrained[i].stranger->distance,
                1e-3 * (1 + retrained[i].stranger->distance)) << i;
  }
}

}  // namespace

TEST(CalibrationFolds, DealsEachClassRoundTheFoldsAndNeverHoldsOutALoneSample) {
  const auto faces = make_faces({7, 2, 1}, {8, 8}, 1);
  const auto plan = rec::plan_folds(faces, 5);
  EXPECT_EQ(plan.folds, 5u);
  std::map<int, std::vector<std::optional<std::size_t>>> by_label;
  for (std::size_t i = 0; i < faces.size(); ++i) by_label[faces[i].label].push_back(plan.holding_out[i]);
  EXPECT_EQ(by_label[2], (std::vector<std::optional<std::size_t>>{0, 1, 2, 3, 4, 0, 1}));
  EXPECT_EQ(by_label[9], (std::vector<std::optional<std::size_t>>{0, 1}));
  EXPECT_EQ(by_label[16], (std::vector<std::optional<std::size_t>>{std::nullopt}));
}

// The algebraic fold models must agree with retraining every fold, including classes whose
// reference sample is held out, classes of different sizes and a class that is never held out.
TEST(CalibrationFolds, DcvDerivesEveryFoldModelWithoutRetraining) {
  const auto faces = make_faces({6, 5, 7, 3, 1, 4}, {20, 24}, 3);
  rec::RecognizerParams params;
  params.dcv.features = rec::FeatureKind::pixels;
  const auto plan = rec::plan_folds(faces, params.threshold.max_folds);
  const auto dcv = rec::train_dcv(params.dcv, faces, &plan);
  ASSERT_TRUE(dcv.held_out_derived);
  expect_same(dcv.held_out, rec::held_out_by_retraining(params, faces, plan));
}

TEST(CalibrationFolds, DcvOnLbpFeaturesDerivesTheSameFoldsToo) {
  const auto faces = make_faces({5, 5, 5, 5}, {46, 56}, 4);
  rec::RecognizerParams params;  // the defaults: LBP histograms
  const auto plan = rec::plan_folds(faces, 3);
  const auto dcv = rec::train_dcv(params.dcv, faces, &plan);
  ASSERT_TRUE(dcv.held_out_derived);
  expect_same(dcv.held_out, rec::held_out_by_retraining(params, faces, plan));
}

TEST(CalibrationFolds, LargeSampleRegimeFallsBackToRetraining) {
  const auto faces = make_faces({30, 30}, {6, 6}, 5);  // d = 36 < N = 60
  rec::RecognizerParams params;
  params.dcv.features = rec::FeatureKind::pixels;
  const auto plan = rec::plan_folds(faces, 5);
  EXPECT_FALSE(rec::train_dcv(params.dcv, faces, &plan).held_out_derived);
  EXPECT_FALSE(rec::held_out_distances(params, faces, plan).empty());
}
