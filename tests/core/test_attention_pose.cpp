// Head pose: Afroze & Hoque's measures against hand-computed values, solvePnP recovering known poses
// of the generic face, and the baseline classifier on rendered faces.
#include <minder/eval/attention/baseline_pose.hpp>
#include <minder/core/attention/head_pose.hpp>

#include <gtest/gtest.h>

#include <random>

namespace a = minder::core::attention;
using minder::core::PoseClass;

namespace {

const a::CameraIntrinsics kCamera{640.0, 640.0, 320.0, 240.0};

// The generic face seen frontally, centred on x = 100 (the model is nearly left-right symmetric).
a::Landmarks frontal_face() {
  a::Landmarks pts{};
  const auto& model = a::face_model();
  for (std::size_t i = 0; i < pts.size(); ++i) pts[i] = cv::Point2f(100.f + model[i].x, 100.f + model[i].y);
  return pts;
}

}  // namespace

TEST(ExpectedValue, IsTheProbabilityWeightedSum) {
  EXPECT_DOUBLE_EQ(a::expected_value({1.0, 2.0, 3.0}, {0.2, 0.3, 0.5}), 2.3);
  EXPECT_DOUBLE_EQ(a::expected_value({}, {}), 0.0);
  EXPECT_THROW((void)a::expected_value({1.0}, {0.5, 0.5}), std::invalid_argument);
}

TEST(BaselineFeatures, NearZeroForAFrontalFace) {
  a::Landmarks pts = frontal_face();
  pts[a::kNoseTip].x = 100.f;  // the model's nose tip is 1.2 mm off-centre
  const auto f = a::baseline_features(pts);
  EXPECT_NEAR(f.expected_pose, 0.0, 0.02);
  EXPECT_NEAR(f.eye_nose, 0.0, 0.02);
}

TEST(BaselineFeatures, HandComputedExpectedPose) {
  // Move the nose tip right by a tenth of the inter-ocular distance: every left-side distance
  // grows by 0.1 and every right-side one shrinks by 0.1 (in inter-ocular units).
  a::Landmarks pts = frontal_face();
  pts[a::kNoseTip].x = 100.f;
  const double iod = a::inter_ocular(pts);
  double el = 0.0, er = 0.0;
  for (int i : a::kLeftSide) el += (100.0 - pts[static_cast<std::size_t>(i)].x) / iod / 13.0;
  for (int i : a::kRightSide) er += (pts[static_cast<std::size_t>(i)].x - 100.0) / iod / 13.0;
  pts[a::kNoseTip].x = static_cast<float>(100.0 + 0.1 * iod);
  const double expected = ((el + 0.1) - (er - 0.1)) / ((el + 0.1) + (er - 0.1));
  EXPECT_NEAR(a::baseline_features(pts).expected_pose, expected, 1e-5);
  EXPECT_GT(a::baseline_features(pts).eye_nose, 0.0);  // nose nearer the right eye
}

TEST(HeadPose, AnglesRoundTripThroughTheRotation) {
  for (const a::PoseAngles in : {a::PoseAngles{30, -10, 5}, a::PoseAngles{-45, 20, -12}, a::PoseAngles{0, 0, 0}}) {
    const auto out = a::angles_from_rotation(a::rotation_from_angles(in));
    EXPECT_NEAR(out.yaw_deg, in.yaw_deg, 1e-9);
    EXPECT_NEAR(out.pitch_deg, in.pitch_deg, 1e-9);
    EXPECT_NEAR(out.roll_deg, in.roll_deg, 1e-9);
  }
}

TEST(HeadPose, YawSignFollowsTheImage) {
  // Turned toward the image's right, the nose tip lands right of the eye midpoint.
  const a::Landmarks pts = a::project_face({25, 0, 0}, {0, 0, 600}, kCamera);
  const cv::Point2f mid = (a::eye_centre(pts, a::kLeftEyeFirst) + a::eye_centre(pts, a::kRightEyeFirst)) * 0.5f;
  EXPECT_GT(pts[a::kNoseTip].x, mid.x + 5.f);
}

TEST(HeadPose, SolvePnPRecoversKnownPosesWithinOneDegree) {
  for (double yaw : {-50.0, -30.0, -10.0, 0.0, 15.0, 35.0, 55.0}) {
    for (double pitch : {-20.0, 0.0, 15.0}) {
      const a::PoseAngles truth{yaw, pitch, 4.0};
      const cv::Vec3d position(-80.0, 40.0, 900.0);
      const auto pose = a::estimate_head_pose(a::project_face(truth, position, kCamera), kCamera);
      ASSERT_TRUE(pose) << yaw << " " << pitch;
      EXPECT_NEAR(pose->angles.yaw_deg, yaw, 1.0) << yaw << " " << pitch;
      EXPECT_NEAR(pose->angles.pitch_deg, pitch, 1.0) << yaw << " " << pitch;
      EXPECT_NEAR(pose->angles.roll_deg, 4.0, 1.0) << yaw << " " << pitch;
      EXPECT_NEAR(pose->position_mm[2], 900.0, 5.0);
      EXPECT_GT(pose->confidence, 0.99);
    }
  }
}

TEST(HeadPose, NoisyLandmarksLowerTheConfidence) {
  std::mt19937 rng(3);
  std::normal_distribution<float> noise(0.f, 4.f);
  a::Landmarks pts = a::project_face({10, 0, 0}, {0, 0, 700}, kCamera);
  const auto clean = a::estimate_head_pose(pts, kCamera);
  for (auto& p : pts) p += cv::Point2f(noise(rng), noise(rng));
  const auto noisy = a::estimate_head_pose(pts, kCamera);
  ASSERT_TRUE(clean && noisy);
  EXPECT_LT(noisy->confidence, clean->confidence - 0.1);
}

TEST(PoseClass, FromYawWithConfigurableBounds) {
  EXPECT_EQ(a::classify_yaw(-20.0), PoseClass::left);
  EXPECT_EQ(a::classify_yaw(14.0), PoseClass::front);
  EXPECT_EQ(a::classify_yaw(16.0), PoseClass::right);
  EXPECT_EQ(a::classify_yaw(16.0, {20.0}), PoseClass::front);
  EXPECT_STREQ(a::to_string(PoseClass::right), "right");
}

TEST(BaselineClassifier, DefaultModelsAreDeterministicAndOrdered) {
  const auto m1 = a::default_baseline_models();
  const auto m2 = a::default_baseline_models();
  for (std::size_t c = 0; c < 3; ++c) EXPECT_DOUBLE_EQ(m1.models[c].mean.expected_pose, m2.models[c].mean.expected_pose);
  EXPECT_LT(m1.models[0].mean.expected_pose, m1.models[1].mean.expected_pose);
  EXPECT_LT(m1.models[1].mean.expected_pose, m1.models[2].mean.expected_pose);
  EXPECT_LT(m1.models[0].mean.eye_nose, m1.models[2].mean.eye_nose);
}

TEST(BaselineClassifier, ClassifiesRenderedFacesAwayFromTheBounds) {
  const auto models = a::default_baseline_models();
  for (const auto& [yaw, expected] : {std::pair{-40.0, PoseClass::left}, std::pair{0.0, PoseClass::front},
                                      std::pair{40.0, PoseClass::right}}) {
    const auto pts = a::project_face({yaw, 5.0, 0.0}, {30, 0, 650}, kCamera);
    const auto r = a::classify_baseline(a::baseline_features(pts), models);
    EXPECT_EQ(r.pose_class, expected) << yaw;
    EXPECT_TRUE(r.within_threshold) << yaw;
  }
}

TEST(BaselineClassifier, TrainingNeedsEveryClass) {
  const auto pts = a::project_face({0, 0, 0}, {0, 0, 650}, kCamera);
  EXPECT_THROW((void)a::train_baseline({{pts, PoseClass::front}, {pts, PoseClass::front}}), std::invalid_argument);
}
