// Eye alignment of recognition crops: find_eyes' plausibility checks, eyes carried with a box,
// the recognition stage's fit schedule, and that aligned probes match aligned training crops
// when the tracker's box is off the face. A scripted landmark detector stands in for dlib: it
// knows where the eyes of each face in the test frame are.
#include <minder/core/recognize/eye_finder.hpp>
#include <minder/core/recognize/recognition_stage.hpp>
#include <minder/core/recognize/retrainer.hpp>

#include "support/face_patterns.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

namespace {

namespace at = minder::core::attention;
namespace rec = minder::core::recognize;
using minder::core::Frame;
using minder::core::FrameResult;
using minder::core::Role;
using minder::core::Track;

const rec::NormalizeParams kAligned = [] {
  rec::NormalizeParams p;
  p.align_eyes = true;
  return p;
}();

// Landmarks whose eyes are the scripted pair whose midpoint lies in the box; counts fits.
struct ScriptedEyes final : at::LandmarkDetector {
  std::vector<rec::EyeCentres> faces;
  int fits = 0;
  std::string_view name() const override { return "scripted"; }
  std::optional<at::Landmarks> fit(const cv::Mat&, const cv::Rect2f& box) override {
    ++fits;
    for (const auto& e : faces) {
      if (!box.contains((e.left + e.right) * 0.5f)) continue;
      at::Landmarks l{};
      for (int i = 0; i < 6; ++i) {
        l[static_cast<std::size_t>(at::kLeftEyeFirst + i)] = e.left;
        l[static_cast<std::size_t>(at::kRightEyeFirst + i)] = e.right;
      }
      return l;
    }
    return std::nullopt;
  }
};

// Where the normalisation puts the eyes of a face drawn in `r` (so the aligned crop of an
// exactly placed face is the face itself).
rec::EyeCentres eyes_of_face_at(const cv::Rect& r) {
  const float y = r.y + static_cast<float>(kAligned.eye_row) * r.height;
  const float half = static_cast<float>(kAligned.eye_distance) * r.width / 2.f;
  const float cx = r.x + r.width / 2.f;
  return {{cx - half, y}, {cx + half, y}};
}

using minder::test::face_pattern;
using minder::test::noisy_copy;

const cv::Rect kPlaces[] = {{20, 20, 46, 56}, {110, 20, 46, 56}, {200, 20, 46, 56}};

// Three people side by side, noisy copies of their patterns.
Frame frame_with(int seed) {
  Frame f{static_cast<std::uint64_t>(seed), seed * 0.1, cv::Mat(100, 270, CV_8U, cv::Scalar(128))};
  for (int i = 0; i < 3; ++i) noisy_copy(face_pattern(i + 1), seed * 7 + i).copyTo(f.image(kPlaces[i]));
  return f;
}

std::shared_ptr<rec::ModelHolder> aligned_model(ScriptedEyes& eyes) {
  rec::TrainingJob j;
  for (int m = 0; m < 5; ++m) {
    const Frame f = frame_with(100 + m);
    for (int i = 0; i < 3; ++i) {
      const auto e = rec::find_eyes(f.image, cv::Rect2f(kPlaces[i]), eyes);
      EXPECT_TRUE(e);
      j.faces.push_back({rec::normalize_face(f.image, cv::Rect2f(kPlaces[i]), e, kAligned), i + 1});
    }
  }
  j.people = {{1, {1, "Ann", Role::master}}, {2, {2, "Bob", Role::known}}, {3, {3, "Cy", Role::known}}};
  auto holder = std::make_shared<rec::ModelHolder>();
  rec::RecognizerParams params;
  params.normalize = kAligned;
  rec::Retrainer trainer(holder, params);
  trainer.submit(j);
  trainer.wait_idle();
  EXPECT_TRUE(holder->load()->recognizer);
  return holder;
}

std::shared_ptr<ScriptedEyes> scripted() {
  auto eyes = std::make_shared<ScriptedEyes>();
  for (const auto& r : kPlaces) eyes->faces.push_back(eyes_of_face_at(r));
  return eyes;
}

// Boxes shifted off the faces by (dx, dy), as a drifting tracker gives them.
FrameResult tracks_off_by(const Frame& f, float dx, float dy) {
  FrameResult r;
  r.seq = f.seq;
  for (int i = 0; i < 3; ++i) {
    Track t;
    t.id = i + 1;
    // The stage crops the face ellipse's box (track::face_region), not the looser reported box.
    const cv::Rect2f face = cv::Rect2f(kPlaces[i]) + cv::Point2f(dx, dy);
    t.ellipse = {{face.x + face.width / 2, face.y + face.height / 2}, face.size(), 0.f};
    t.box = {face.x - 10, face.y - 10, face.width + 20, face.height + 20};
    t.state = minder::core::TrackState::confirmed;
    r.tracks.push_back(t);
  }
  return r;
}

TEST(FindEyes, ReturnsTheEyeCentresOfAPlausibleFit) {
  ScriptedEyes eyes;
  eyes.faces = {eyes_of_face_at(kPlaces[0])};
  const cv::Mat img(100, 270, CV_8UC3, cv::Scalar::all(90));
  const auto e = rec::find_eyes(img, cv::Rect2f(kPlaces[0]), eyes);
  ASSERT_TRUE(e);
  EXPECT_NEAR(e->left.x, eyes.faces[0].left.x, 1e-4);
  EXPECT_NEAR(e->right.y, eyes.faces[0].right.y, 1e-4);
  EXPECT_FALSE(rec::find_eyes(img, cv::Rect2f(kPlaces[2]), eyes)) << "the fit fails: no eyes";
}

TEST(FindEyes, RefusesEyesOutsideTheBoxTooCloseOrSteep) {
  ScriptedEyes eyes;
  const cv::Mat img(100, 270, CV_8U, cv::Scalar(90));
  const cv::Rect2f box(kPlaces[0]);
  const cv::Point2f c(box.x + box.width / 2, box.y + 20);
  eyes.faces = {{c - cv::Point2f(30, 0), c + cv::Point2f(30, 0)}};  // wider than the box
  EXPECT_FALSE(rec::find_eyes(img, box, eyes));
  eyes.faces = {{c - cv::Point2f(2, 0), c + cv::Point2f(2, 0)}};  // 4 px apart in a 46 px face
  EXPECT_FALSE(rec::find_eyes(img, box, eyes));
  eyes.faces = {{c - cv::Point2f(6, 10), c + cv::Point2f(6, 10)}};  // tilted past 45°
  EXPECT_FALSE(rec::find_eyes(img, box, eyes));
  eyes.faces = {{c + cv::Point2f(10, 0), c - cv::Point2f(10, 0)}};  // left and right swapped
  EXPECT_FALSE(rec::find_eyes(img, box, eyes));
}

TEST(FindEyes, EyesMoveAndScaleWithTheirBox) {
  const cv::Rect2f a(10, 20, 40, 50), b(30, 10, 80, 100);
  const rec::EyeCentres e{{20, 35}, {40, 37}};
  const auto f = rec::eyes_in_box(e, a);
  const auto back = rec::eyes_from_box(f, a);
  EXPECT_NEAR(back.left.x, 20, 1e-4);
  EXPECT_NEAR(back.right.y, 37, 1e-4);
  const auto moved = rec::eyes_from_box(f, b);
  EXPECT_NEAR(moved.left.x, 30 + 80 * 0.25, 1e-4);
  EXPECT_NEAR(moved.right.y, 10 + 100 * 0.34, 1e-4);
}

// Eleven frames of the three tracks with eye fits every 5 frames and `align_budget` fits a
// frame: the fits on each frame and each frame's result.
struct AlignRun {
  std::vector<int> fits_per_frame;
  std::vector<FrameResult> results;
};

AlignRun eleven_frames(int align_budget) {
  auto eyes = scripted();
  auto holder = aligned_model(*eyes);
  eyes->fits = 0;
  rec::RecognitionStageParams params;
  params.align_interval = 5;
  params.align_budget = align_budget;
  rec::RecognitionStage stage(holder, params, eyes);
  AlignRun run;
  for (int i = 0; i < 11; ++i) {
    const Frame f = frame_with(i);
    FrameResult r = tracks_off_by(f, 0, 0);
    const int before = eyes->fits;
    stage.process(f, r);
    run.fits_per_frame.push_back(eyes->fits - before);
    run.results.push_back(r);
  }
  return run;
}

TEST(RecognitionStage, FitsEachTrackWhenNewThenEveryAlignInterval) {
  EXPECT_EQ(eleven_frames(0).fits_per_frame, (std::vector<int>{3, 0, 0, 0, 0, 3, 0, 0, 0, 0, 3}))
      << "three tracks, fitted on frames 0, 5 and 10";
}

TEST(RecognitionStage, AnAlignBudgetBoundsTheFitsPerFrameAndNewTracksWaitForTheirFirst) {
  const AlignRun run = eleven_frames(1);
  EXPECT_EQ(run.fits_per_frame, (std::vector<int>{1, 1, 1, 0, 0, 1, 1, 1, 0, 0, 1}))
      << "one fit a frame, new tracks first, each track refitted every align_interval frames";
  const auto& first = run.results[0].tracks;
  EXPECT_EQ(first[0].identity.window, 1) << "the first track is fitted and voted on at once";
  EXPECT_EQ(first[1].identity.window, 0) << "a track waiting for its first fit casts no vote";
  EXPECT_EQ(first[2].identity.window, 0);
  for (const Track& t : run.results[2].tracks)
    EXPECT_GE(t.identity.window, 1) << "track " << t.id << " fitted by frame 2";
}

TEST(RecognitionStage, RejectsANegativeAlignBudget) {
  rec::RecognitionStageParams params;
  params.align_budget = -1;
  EXPECT_THROW(rec::RecognitionStage(std::make_shared<rec::ModelHolder>(), params), std::invalid_argument);
}

TEST(RecognitionStage, NoFitsForAModelTrainedWithoutAlignment) {
  auto eyes = scripted();
  auto holder = std::make_shared<rec::ModelHolder>();
  rec::TrainingJob j;
  for (int m = 0; m < 5; ++m)
    for (int i = 0; i < 3; ++i) j.faces.push_back({noisy_copy(face_pattern(i + 1), m * 3 + i), i + 1});
  j.people = {{1, {1, "Ann", Role::master}}, {2, {2, "Bob", Role::known}}, {3, {3, "Cy", Role::known}}};
  rec::Retrainer trainer(holder, rec::RecognizerParams{});
  trainer.submit(j);
  trainer.wait_idle();
  rec::RecognitionStage stage(holder, {}, eyes);
  const Frame f = frame_with(1);
  FrameResult r = tracks_off_by(f, 0, 0);
  stage.process(f, r);
  EXPECT_EQ(eyes->fits, 0);
}

TEST(RecognitionStage, AlignedProbesMatchAlignedTrainingWhenTheBoxIsOffTheFace) {
  auto eyes = scripted();
  auto holder = aligned_model(*eyes);
  // Boxes 9 px right and 7 px down of the faces: the eyes still sit where they are.
  const auto run = [&](std::shared_ptr<at::LandmarkDetector> landmarks) {
    rec::RecognitionStage stage(holder, {rec::VoteParams{5, 3}}, std::move(landmarks));
    FrameResult r;
    for (int i = 0; i < 5; ++i) {
      const Frame f = frame_with(20 + i);
      r = tracks_off_by(f, 9, 7);
      stage.process(f, r);
    }
    return r;
  };
  const FrameResult aligned = run(eyes);
  const FrameResult boxed = run(nullptr);
  double aligned_distance = 0, boxed_distance = 0;
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(aligned.tracks[static_cast<std::size_t>(i)].identity.person_id, i + 1) << "track " << i + 1;
    aligned_distance += aligned.tracks[static_cast<std::size_t>(i)].identity.distance.value_or(1e9);
    boxed_distance += boxed.tracks[static_cast<std::size_t>(i)].identity.distance.value_or(1e9);
  }
  EXPECT_LT(aligned_distance, 0.5 * boxed_distance);
}

TEST(RecognitionStage, RejectsAZeroAlignInterval) {
  rec::RecognitionStageParams params;
  params.align_interval = 0;
  EXPECT_THROW(rec::RecognitionStage(std::make_shared<rec::ModelHolder>(), params), std::invalid_argument);
}

}  // namespace
