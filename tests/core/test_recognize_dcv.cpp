#include <minder/core/recognize/dcv.hpp>
#include <minder/core/recognize/recognizer.hpp>

#include <gtest/gtest.h>

#include <random>

namespace {

namespace rec = minder::core::recognize;

// Class c is a random pattern plus per-sample noise: what DCV has to separate.
std::vector<rec::LabelledFace> make_faces(const std::vector<int>& per_class, cv::Size size, double noise,
                                          std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<rec::LabelledFace> out;
  for (std::size_t c = 0; c < per_class.size(); ++c) {
    cv::Mat base(size, CV_32F);
    cv::randu(base, 40, 215);
    for (int m = 0; m < per_class[c]; ++m) {
      cv::Mat n(size, CV_32F);
      cv::theRNG().state = rng();
      cv::randn(n, 0, noise);
      cv::Mat face;
      cv::Mat(base + n).convertTo(face, CV_8U);
      out.push_back({face, static_cast<int>(c) * 10 + 3});
    }
  }
  return out;
}

rec::DcvParams pixels() {
  rec::DcvParams p;
  p.features = rec::FeatureKind::pixels;
  return p;
}

double row_distance(const cv::Mat& a, const cv::Mat& b) { return cv::norm(a, b, cv::NORM_L2); }

TEST(Dcv, SmallSampleEveryTrainingSampleOfAClassMapsToItsCommonVector) {
  // d = 400 > N = 14, unequal class sizes.
  const auto faces = make_faces({3, 5, 2, 4}, {20, 20}, 12.0, 1);
  const rec::DcvClassifier dcv(pixels(), faces);
  ASSERT_TRUE(dcv.exact_null_space());
  ASSERT_EQ(dcv.omegas().rows, 4);
  ASSERT_EQ(dcv.omegas().cols, 3);  // C - 1
  double spread = 0.0;
  for (const auto& f : faces) {
    const auto& labels = dcv.labels();
    const int row = static_cast<int>(std::find(labels.begin(), labels.end(), f.label) - labels.begin());
    spread = std::max(spread, row_distance(dcv.project(f.face), dcv.omegas().row(row)));
  }
  double nearest_other = 1e30;
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j) nearest_other = std::min(nearest_other, row_distance(dcv.omegas().row(i), dcv.omegas().row(j)));
  EXPECT_GT(nearest_other, 0.1);
  EXPECT_LT(spread, 1e-4 * nearest_other);  // the same Ω up to float rounding
}

TEST(Dcv, LargeSampleRegimeUsesApproximateNullSpaceAndStillSeparates) {
  // d = 16 <= N - C = 57: S_W has full rank, no exact null space.
  const auto faces = make_faces({20, 20, 20}, {4, 4}, 4.0, 2);
  const rec::DcvClassifier dcv(pixels(), faces);
  EXPECT_FALSE(dcv.exact_null_space());
  EXPECT_EQ(dcv.omegas().cols, 2);
  // Samples of a class land near, not on, its Ω_c: every training sample is still nearest its own.
  int right = 0;
  for (const auto& f : faces) right += dcv.distances(f.face).front().label == f.label ? 1 : 0;
  EXPECT_EQ(right, 60);
}

TEST(Dcv, ClassifiesUnseenSamplesAndRoundTripsThroughSerialisation) {
  auto all = make_faces({6, 6, 6, 6, 6}, {24, 28}, 20.0, 4);
  std::vector<rec::LabelledFace> train, probe;
  for (std::size_t i = 0; i < all.size(); ++i) (i % 6 < 4 ? train : probe).push_back(all[i]);
  rec::RecognizerParams p;
  p.normalize.size = {24, 28};
  for (auto features : {rec::FeatureKind::pixels, rec::FeatureKind::lbp}) {
    p.dcv.features = features;
    p.dcv.lbp = {8, 4};
    const auto model = rec::Recognizer::train(p, train);
    const auto copy = rec::Recognizer::deserialize(model->serialize());
    for (const auto& f : probe) {
      const auto m = model->predict(f.face);
      EXPECT_EQ(m.nearest, f.label) << rec::to_string(features);
      const auto n = copy->predict(f.face);
      EXPECT_EQ(n.nearest, m.nearest);
      EXPECT_NEAR(n.distance, m.distance, 1e-6 * (1 + m.distance));
      EXPECT_EQ(n.label, m.label);
    }
  }
}

TEST(Dcv, EigenAndGramSchmidtBasesGiveTheSameDistances) {
  const auto faces = make_faces({3, 5, 2, 4}, {20, 20}, 12.0, 8);
  const auto probes = make_faces({2, 2, 2, 2}, {20, 20}, 12.0, 9);
  rec::DcvParams eig = pixels(), gs = pixels();
  eig.basis = rec::DcvBasis::eigen;
  gs.basis = rec::DcvBasis::gram_schmidt;
  const rec::DcvClassifier a(eig, faces), b(gs, faces);
  for (const auto& f : probes) {
    const auto da = a.distances(f.face), db = b.distances(f.face);
    ASSERT_EQ(da.size(), db.size());
    for (std::size_t i = 0; i < da.size(); ++i) {
      EXPECT_EQ(da[i].label, db[i].label);
      EXPECT_NEAR(da[i].distance, db[i].distance, 1e-4 * (1 + da[i].distance));
    }
  }
}

TEST(Dcv, RejectsUnusableTrainingSets) {
  EXPECT_THROW(rec::DcvClassifier(pixels(), make_faces({4}, {10, 10}, 5, 5)), std::invalid_argument);
  auto mixed = make_faces({2, 2}, {10, 10}, 5, 6);
  mixed.push_back({cv::Mat(12, 10, CV_8U, cv::Scalar(1)), 3});
  EXPECT_THROW(rec::DcvClassifier(pixels(), mixed), std::invalid_argument);
}

TEST(OpenCvRecognisers, SameInterfaceClassifiesGeneratedFaces) {
  auto all = make_faces({5, 5, 5}, {24, 28}, 15.0, 7);
  std::vector<rec::LabelledFace> train, probe;
  for (std::size_t i = 0; i < all.size(); ++i) (i % 5 < 3 ? train : probe).push_back(all[i]);
  for (auto method : {rec::Method::eigen, rec::Method::fisher, rec::Method::lbph}) {
    rec::RecognizerParams p;
    p.method = method;
    p.normalize.size = {24, 28};
    p.lbph.grid_x = p.lbph.grid_y = 4;
    const auto model = rec::Recognizer::train(p, train);
    EXPECT_EQ(model->thresholds().size(), 3u);
    const auto copy = rec::Recognizer::deserialize(model->serialize());
    for (const auto& f : probe) {
      EXPECT_EQ(model->predict(f.face).nearest, f.label) << rec::to_string(method);
      EXPECT_EQ(copy->predict(f.face).nearest, f.label) << rec::to_string(method);
    }
  }
}

}  // namespace
