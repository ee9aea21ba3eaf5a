// The attention stage over hand-made tracks: every person in the frame gets a pose and a target,
// dwell accumulates, events start and end. Landmarks come from a fake detector that renders the
// generic face at a pose chosen per track; one test runs dlib's predictor on a shared Helen photo.
#include <minder/core/attention/attention_stage.hpp>
#include <minder/eval/attention/baseline_pose.hpp>

#include <support/shared_data.hpp>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>

namespace a = minder::core::attention;
using namespace minder::core;

namespace {

const a::CameraIntrinsics kCamera{640.0, 640.0, 320.0, 240.0};

// Renders, for the track whose box centre is nearest, the face at that person's pose.
class RenderedLandmarks final : public a::LandmarkDetector {
 public:
  struct Person {
    cv::Vec3d position_mm;
    a::PoseAngles pose;
  };
  std::vector<Person> people;

  std::string_view name() const override { return "rendered"; }
  std::optional<a::Landmarks> fit(const cv::Mat&, const cv::Rect2f& box) override {
    const cv::Point2f c(box.x + box.width / 2, box.y + box.height / 2);
    const Person* best = nullptr;
    double best_d = 1e9;
    for (const auto& p : people) {
      const cv::Point2f at(static_cast<float>(kCamera.fx * p.position_mm[0] / p.position_mm[2] + kCamera.cx),
                           static_cast<float>(kCamera.fy * p.position_mm[1] / p.position_mm[2] + kCamera.cy));
      const double d = cv::norm(at - c);
      if (d < best_d) best_d = d, best = &p;
    }
    if (!best) return std::nullopt;
    return a::project_face(best->pose, best->position_mm, kCamera);
  }
};

Track track_at(int id, const cv::Vec3d& pos) {
  Track t;
  t.id = id;
  t.state = TrackState::confirmed;
  const float u = static_cast<float>(kCamera.fx * pos[0] / pos[2] + kCamera.cx);
  const float v = static_cast<float>(kCamera.fy * pos[1] / pos[2] + kCamera.cy);
  t.box = {u - 50.f, v - 60.f, 100.f, 110.f};  // the reported (head) box around the face
  t.ellipse = {{u, v}, {80.f, 80.f}, 0.f};       // the face the landmarks are fitted in
  return t;
}

double yaw_toward(const cv::Vec3d& head_mm, double bearing_deg, double range_m) {
  const double b = bearing_deg * CV_PI / 180.0;
  const double dx = range_m * std::sin(b) - head_mm[0] / 1000.0, dz = range_m * std::cos(b) - head_mm[2] / 1000.0;
  return std::atan2(dx, -dz) * 180.0 / CV_PI;
}

}  // namespace

TEST(AttentionStage, EveryTrackGetsItsTargetAndDwell) {
  auto landmarks = std::make_shared<RenderedLandmarks>();
  auto registry = std::make_shared<a::ObjectRegistry>();
  for (const auto& [name, bearing] : {std::pair{"plant", -30.0}, std::pair{"screen", 0.0}, std::pair{"door", 30.0}}) {
    a::ObjectSpec spec;
    spec.name = name;
    spec.bearing_deg = bearing;
    (void)registry->add(spec);
  }

  // The nose tip sits ~37 mm in front of the model origin; aim from the origin is close enough.
  const cv::Vec3d p1(-500, 0, 2000), p2(0, 50, 1800), p3(600, -30, 2300);
  landmarks->people = {{p1, {yaw_toward(p1, 30.0, 1.0), 0, 0}},
                       {p2, {yaw_toward(p2, -30.0, 1.0), 5, 0}},
                       {p3, {yaw_toward(p3, 0.0, 1.0), -5, 3}}};
  a::AttentionStageParams params;
  params.intrinsics = kCamera;
  params.keep_landmarks = true;
  auto stage = a::make_attention_stage(params, landmarks, registry);
  EXPECT_EQ(stage->name(), "attention");

  Frame frame{0, 0.0, cv::Mat(480, 640, CV_8UC3, cv::Scalar::all(0))};
  FrameResult first;
  first.tracks = {track_at(1, p1), track_at(2, p2), track_at(3, p3)};
  Track lost = track_at(4, p2);
  lost.state = TrackState::lost;
  first.tracks.push_back(lost);
  stage->process(frame, first);
  ASSERT_EQ(first.attention.size(), 3u);
  const std::map<int, std::string> expected{{1, "door"}, {2, "plant"}, {3, "screen"}};
  for (const auto& att : first.attention) {
    ASSERT_TRUE(att.target) << att.track_id;
    EXPECT_EQ(att.target->name, expected.at(att.track_id));
    EXPECT_EQ(att.landmarks.size(), 68u);
    EXPECT_GT(att.confidence, 0.9);
  }
  EXPECT_EQ(first.attention[0].pose_class, PoseClass::right);
  EXPECT_EQ(first.attention[1].pose_class, PoseClass::left);
  EXPECT_EQ(first.attention_events.size(), 3u);

  frame.seq = 1;
  frame.t = 0.4;
  FrameResult second;
  second.tracks = {track_at(1, p1), track_at(3, p3)};  // person 2 has left
  stage->process(frame, second);
  ASSERT_EQ(second.attention.size(), 2u);
  EXPECT_NEAR(second.attention[0].dwell_ms, 400.0, 1e-6);
  ASSERT_EQ(second.attention_events.size(), 1u);
  EXPECT_EQ(second.attention_events[0].kind, AttentionEventKind::end);
  EXPECT_EQ(second.attention_events[0].track_id, 2);
  EXPECT_NEAR(second.attention_events[0].dwell_ms, 400.0, 1e-6);
}

TEST(AttentionStage, SmoothsThePosePerTrack) {
  auto landmarks = std::make_shared<RenderedLandmarks>();
  const cv::Vec3d p(0, 0, 1500);
  landmarks->people = {{p, {0, 0, 0}}};
  a::AttentionStageParams params;
  params.intrinsics = kCamera;
  params.smoothing = 0.5;
  auto stage = a::make_attention_stage(params, landmarks, std::make_shared<a::ObjectRegistry>());
  Frame frame{0, 0.0, cv::Mat(480, 640, CV_8UC1, cv::Scalar::all(0))};
  FrameResult r0;
  r0.tracks = {track_at(7, p)};
  stage->process(frame, r0);
  landmarks->people[0].pose.yaw_deg = 20.0;
  FrameResult r1;
  r1.tracks = {track_at(7, p)};
  stage->process(frame, r1);
  ASSERT_EQ(r1.attention.size(), 1u);
  EXPECT_NEAR(r1.attention[0].yaw_deg, 10.0, 0.5);
  EXPECT_EQ(r0.attention[0].target->object_id, a::kRobotId);
}

TEST(AttentionStage, RejectsBadParameters) {
  a::AttentionStageParams params;
  params.smoothing = 0.0;
  EXPECT_THROW((void)a::make_attention_stage(params, std::make_shared<RenderedLandmarks>(),
                                             std::make_shared<a::ObjectRegistry>()),
               std::invalid_argument);
  EXPECT_THROW((void)a::make_attention_stage({}, nullptr, std::make_shared<a::ObjectRegistry>()), std::invalid_argument);
}

namespace {

std::shared_ptr<a::LandmarkDetector> shared_dlib() {
  static const std::shared_ptr<a::LandmarkDetector> detector = a::create_landmark_detector({});
  return detector;
}

}  // namespace

TEST(DlibLandmarks, FitsAHelenFaceAndItsPose) {
  MINDER_REQUIRE_SHARED_DATA(dir, "landmarks/helen_testset_first40");
  if (!std::filesystem::exists(a::LandmarkParams{}.dlib_model)) GTEST_SKIP() << "dlib model not installed";
  const cv::Mat grey = cv::imread((dir / "2968560214_1.jpg").string(), cv::IMREAD_GRAYSCALE);
  ASSERT_FALSE(grey.empty());
  std::ifstream pts_file(dir / "2968560214_1.pts");
  std::string line;
  a::Landmarks truth{};
  std::size_t n = 0;
  while (std::getline(pts_file, line) && n < truth.size()) {
    float x = 0, y = 0;
    if (std::sscanf(line.c_str(), "%f %f", &x, &y) == 2) truth[n++] = {x - 1.f, y - 1.f};
  }
  ASSERT_EQ(n, 68u);
  // A box like dlib's detector's: the span of the brows-to-chin points, square.
  cv::Rect2f box = cv::boundingRect(std::vector<cv::Point2f>(truth.begin(), truth.end()));
  const auto fitted = shared_dlib()->fit(grey, box);
  ASSERT_TRUE(fitted);
  double err = 0;
  for (std::size_t i = 0; i < truth.size(); ++i) err += cv::norm((*fitted)[i] - truth[i]);
  EXPECT_LT(err / 68.0 / a::inter_ocular(truth), 0.1);
  const auto k = a::default_intrinsics(grey.size());
  const auto pose_fit = a::estimate_head_pose(*fitted, k), pose_truth = a::estimate_head_pose(truth, k);
  ASSERT_TRUE(pose_fit && pose_truth);
  EXPECT_NEAR(pose_fit->angles.yaw_deg, pose_truth->angles.yaw_deg, 8.0);
}

TEST(AttentionStage, FitBudgetBoundsFitsPerFrameAndRepeatsTheLastPose) {
  // Counts the fits the stage asks for.
  struct Counting final : a::LandmarkDetector {
    RenderedLandmarks inner;
    int fits = 0;
    std::string_view name() const override { return "counting"; }
    std::optional<a::Landmarks> fit(const cv::Mat& g, const cv::Rect2f& box) override {
      ++fits;
      return inner.fit(g, box);
    }
  };
  auto landmarks = std::make_shared<Counting>();
  const cv::Vec3d p1(-500, 0, 2000), p2(0, 50, 1800), p3(600, -30, 2300);
  landmarks->inner.people = {{p1, {0, 0, 0}}, {p2, {0, 0, 0}}, {p3, {0, 0, 0}}};
  a::AttentionStageParams params;
  params.intrinsics = kCamera;
  params.smoothing = 1.0;
  params.fit_budget = 1;
  auto stage = a::make_attention_stage(params, landmarks, std::make_shared<a::ObjectRegistry>());
  Frame frame{0, 0.0, cv::Mat(480, 640, CV_8UC1, cv::Scalar::all(0))};
  std::vector<std::size_t> entries;
  std::vector<double> yaw_of_1;
  for (int k = 0; k < 6; ++k) {
    if (k == 3) landmarks->inner.people[0].pose.yaw_deg = 25.0;  // person 1 turns; refitted at frame 3
    if (k == 4) landmarks->inner.people[0].pose.yaw_deg = -25.0; // not refitted until frame 6
    frame.seq = static_cast<std::uint64_t>(k);
    frame.t = k / 30.0;
    FrameResult r;
    r.tracks = {track_at(1, p1), track_at(2, p2), track_at(3, p3)};
    const int before = landmarks->fits;
    stage->process(frame, r);
    EXPECT_EQ(landmarks->fits - before, 1) << "frame " << k;
    entries.push_back(r.attention.size());
    for (const auto& att : r.attention)
      if (att.track_id == 1) yaw_of_1.push_back(att.yaw_deg);
  }
  // Tracks enter as they get their first fit, then keep an entry on every frame.
  EXPECT_EQ(entries, (std::vector<std::size_t>{1, 2, 3, 3, 3, 3}));
  ASSERT_EQ(yaw_of_1.size(), 6u);
  EXPECT_NEAR(yaw_of_1[2], 0.0, 1.0);
  EXPECT_NEAR(yaw_of_1[3], 25.0, 1.0);  // refitted
  EXPECT_NEAR(yaw_of_1[4], 25.0, 1.0);  // repeated: the turn to -25 is not seen yet
  EXPECT_NEAR(yaw_of_1[5], 25.0, 1.0);
}
