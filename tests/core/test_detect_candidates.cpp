// FaceDetector::scan's candidates, on the synthetic scene of a face the fused detector's verifier
// refuses (dlib_faces 2007_007763.jpg 381,89: a turned face; type A seed 2): detect() finds it on
// almost no frame, scan() reports it as a candidate on most of them, never on grey frames, and
// never where a face is confirmed, and centred where the verifier puts the face (not on the
// cascade's cheek-shifted box); in synthetic B seed 2 it is found in the first full scans (the
// candidate cascade's second grid of levels). Skipped when ../shared/data is absent.
#include <minder/core/detect/factory.hpp>
#include <minder/core/detect/grouping.hpp>
#include <minder/eval/track/face_photos.hpp>
#include <minder/eval/track/synthetic_scene.hpp>

#include <support/shared_data.hpp>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

namespace {

namespace mc = minder::core;
namespace track = minder::core::track;

constexpr int kFrames = 30;

bool near(const std::vector<mc::Detection>& found, const cv::Rect2f& truth) {
  return std::any_of(found.begin(), found.end(), [&](const mc::Detection& d) { return mc::iou(d.box, truth) >= 0.3f; });
}

// The synthetic scene `type`, seed 2, rendered from the dlib_faces photos in `dir`; `face0` gets
// the photo label of its face 0 (the turned face these tests are about).
track::SyntheticScene seed2_scene(const std::filesystem::path& dir, track::SceneType type, std::string& face0) {
  track::SceneParams sp;
  sp.type = type;
  sp.seed = 2;
  const auto photos = track::load_face_photos(dir, dir / "gt_boxes.csv");
  track::SyntheticScene scene(photos.faces, sp);
  face0 = photos.labels[scene.photo_indices().at(0)];
  return scene;
}

TEST(FusedCandidates, AFaceTheVerifierRefusesIsACandidateOnColourFramesOnly) {
  MINDER_REQUIRE_SHARED_DATA(dir, "detection/dlib_faces");
  std::string face0;
  const track::SyntheticScene scene = seed2_scene(dir, track::SceneType::A, face0);
  ASSERT_EQ(face0, "2007_007763.jpg 381,89,45,44");
  const auto detector = mc::create_face_detector(mc::DetectorParams{});
  const std::vector<mc::ScanSlice> whole{{cv::Rect(cv::Point(), scene.size())}};
  int detected = 0, candidate = 0;
  for (int k = 0; k < kFrames; ++k) {
    const track::SceneFrame f = scene.render(k);
    const cv::Rect2f truth = f.faces.at(0).box;
    const mc::ScanResult found = detector->scan(f.image, whole);
    // scan's faces are detect's, and a candidate never sits on a confirmed face.
    ASSERT_EQ(found.faces.size(), detector->detect(f.image).size());
    for (const auto& c : found.candidates)
      for (const auto& d : found.faces) EXPECT_LE(mc::iou(c.box, d.box), 0.4f);
    detected += near(found.faces, truth);
    candidate += near(found.candidates, truth);
    cv::Mat grey;
    cv::cvtColor(f.image, grey, cv::COLOR_BGR2GRAY);
    EXPECT_TRUE(detector->scan(grey, whole).candidates.empty()) << "frame " << k;
  }
  EXPECT_LE(detected, 3);                    // measured 1 of 30
  EXPECT_GE(candidate, kFrames / 2);         // measured 22 of 30
}

// The cascade's box of this turned face, mapped by the frontal median, sits 0.24 dlib widths
// toward the visible cheek; placed on the verifier's best (sub-threshold) window it is centred
// on the annotation. Its size stays the mapped one (the verifier's window has a fixed size).
TEST(FusedCandidates, ATurnedFacesCandidateIsCentredWhereTheVerifierPutsTheFace) {
  MINDER_REQUIRE_SHARED_DATA(dir, "detection/dlib_faces");
  std::string face0;
  const track::SyntheticScene scene = seed2_scene(dir, track::SceneType::A, face0);
  const auto detector = mc::create_face_detector(mc::DetectorParams{});
  std::vector<float> dx, dy, width;
  for (int k = 0; k < kFrames; ++k) {
    const track::SceneFrame f = scene.render(k);
    const cv::Rect2f truth = f.faces.at(0).box;
    for (const auto& c : detector->scan(f.image, {{cv::Rect(cv::Point(), scene.size())}}).candidates) {
      if (mc::iou(c.box, truth) < 0.3f) continue;
      dx.push_back((c.box.x + c.box.width / 2 - truth.x - truth.width / 2) / truth.width);
      dy.push_back((c.box.y + c.box.height / 2 - truth.y - truth.height / 2) / truth.width);
      width.push_back(c.box.width / truth.width);
    }
  }
  ASSERT_GE(dx.size(), static_cast<std::size_t>(kFrames / 2));
  const auto median = [](std::vector<float> v) {
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
  EXPECT_LE(std::abs(median(dx)), 0.1f);  // measured -0.07; 0.24 with the mapped box alone
  EXPECT_LE(std::abs(median(dy)), 0.1f);  // measured 0.004
  EXPECT_NEAR(median(width), 0.89f, 0.05f);  // measured 0.89, with the mapped box alone too
}

// The same turned face in synthetic B seed 2 (with two other faces) falls between the candidate
// cascade's levels at step 1.1: on frame 0, the tracker's first full scan, that grid gives it 3
// raw hits, below its 3 neighbours. The second grid, offset by half a step, finds it; a window
// around a live track (new_faces false) gets the plain one-grid search, which misses it. (Over
// frames 0-29, whole-frame scans: two grids 20, one grid 17; frames 10-20 both miss it.)
TEST(FusedCandidates, ATurnedFaceBetweenTheCascadesLevelsIsFoundInTheFirstFullScans) {
  MINDER_REQUIRE_SHARED_DATA(dir, "detection/dlib_faces");
  std::string face0;
  const track::SyntheticScene scene = seed2_scene(dir, track::SceneType::B, face0);
  ASSERT_EQ(face0, "2007_007763.jpg 381,89,45,44");
  const auto detector = mc::create_face_detector(mc::DetectorParams{});
  const cv::Rect frame(cv::Point(), scene.size());
  const track::SceneFrame f = scene.render(0);
  const auto face = std::find_if(f.faces.begin(), f.faces.end(), [](const auto& g) { return g.id == 0; });
  ASSERT_NE(face, f.faces.end());
  EXPECT_TRUE(near(detector->scan(f.image, {{frame}}).candidates, face->box));
  mc::ScanSlice around_track{frame};
  around_track.new_faces = false;
  EXPECT_FALSE(near(detector->scan(f.image, {around_track}).candidates, face->box));
  // The second grid is what finds it: the first grid alone does not.
  mc::DetectorParams one_grid;
  one_grid.fused.candidate_between_levels = false;
  EXPECT_FALSE(near(mc::create_face_detector(one_grid)->scan(f.image, {{frame}}).candidates, face->box));
}

TEST(FusedCandidates, WithoutACandidateCascadeThereAreNone) {
  MINDER_REQUIRE_SHARED_DATA(dir, "detection/dlib_faces");
  std::string face0;
  const track::SyntheticScene scene = seed2_scene(dir, track::SceneType::A, face0);
  mc::DetectorParams params;
  params.fused.candidate_cascade.clear();
  const auto detector = mc::create_face_detector(params);
  for (int k = 0; k < 5; ++k)
    EXPECT_TRUE(detector->scan(scene.render(k).image, {{cv::Rect(cv::Point(), scene.size())}}).candidates.empty());
}

}  // namespace
