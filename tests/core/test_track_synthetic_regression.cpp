// Regression of the full tracking stage on the synthetic multi-face scenes rendered from the
// shared dlib_faces photos (minder-eval tracking-synth, 300 frames), thresholds = the measured
// figures minus a margin (runs vary by about 0.005 between identical invocations). Seeds are
// chosen for what they exercise: B seed 3 has three faces the default detector finds; C seed
// 1 crosses a face behind one that only the Haar region scan or the candidate births confirm;
// B seed 1 holds a face only the candidate births start; A seed 2 a turned face followed on
// its candidates alone. Skipped when
// ../shared/data is absent.
#include <minder/eval/track/face_photos.hpp>
#include <minder/core/track/face_box.hpp>
#include <minder/eval/track/metrics.hpp>
#include <minder/eval/track/synthetic_scene.hpp>
#include <minder/core/track/tracking_stage.hpp>

#include <support/shared_data.hpp>

#include <gtest/gtest.h>

namespace {

namespace track = minder::core::track;

track::CardinalityResult run(const std::filesystem::path& dir, track::SceneType type, std::uint64_t seed,
                             const track::TrackingStageParams& params) {
  track::SceneParams sp;
  sp.type = type;
  sp.seed = seed;
  const track::SyntheticScene scene(track::load_face_photos(dir, dir / "gt_boxes.csv").faces, sp);
  track::TrackingStageParams p = params;
  p.tracker.seed = seed;
  track::TrackingStage stage(p);
  track::CardinalityScore score;
  for (int k = 0; k < sp.frames; ++k) {
    track::SceneFrame f = scene.render(k);
    minder::core::FrameResult result;
    stage.process({static_cast<std::uint64_t>(k), f.t, f.image}, result);
    // The truth (dlib boxes) in the reported convention, as minder-eval tracking-synth scores it.
    for (auto& g : f.faces) g.box = track::face_box_of(g.box, p.tracker.face_box);
    score.add(f.faces, result.tracks);
  }
  return score.result();
}

// Every scene here must keep its identities through the whole run.
void expect_at_least(const track::CardinalityResult& r, double min_mc, double max_fc) {
  EXPECT_GE(r.mc, min_mc);
  EXPECT_LE(r.fc, max_fc);
  EXPECT_EQ(r.id_switches, 0);
}

TEST(SyntheticTrackingRegression, TypeBSeed3ThreeFacesWithoutOverlap) {
  MINDER_REQUIRE_SHARED_DATA(dir, "detection/dlib_faces");
  // measured mc 0.983-0.991, fc 0.006-0.013 (0.984 / 0.011 with candidate births)
  expect_at_least(run(dir, track::SceneType::B, 3, {}), 0.97, 0.025);
}

// B seed 1's face 1 (2008_002079.jpg 122,134, slightly turned) is one the verifier refuses:
// only the candidate births start its track (without them it is found at frame 150, mc 0.83).
TEST(SyntheticTrackingRegression, TypeBSeed1AFaceOnlyTheCandidatesFind) {
  MINDER_REQUIRE_SHARED_DATA(dir, "detection/dlib_faces");
  expect_at_least(run(dir, track::SceneType::B, 1, {}), 0.97, 0.02);  // measured 0.988 / 0.009
}

// A seed 2's face (2007_007763.jpg 381,89, turned) is a candidate on almost every frame and
// confirmed on almost none; its candidates are placed where the verifier puts the face, not
// on the cascade's cheek-shifted box (before: mc 0.933, fc 0.043, a third of its frames off).
TEST(SyntheticTrackingRegression, TypeASeed2ATurnedFaceFollowedOnItsCandidates) {
  MINDER_REQUIRE_SHARED_DATA(dir, "detection/dlib_faces");
  expect_at_least(run(dir, track::SceneType::A, 2, {}), 0.97, 0.01);  // measured 0.980 / 0.003
}

// B seed 2: the same face among two others falls between the candidate cascade's levels; the
// second grid of the full scans finds it on frame 0 (before: born at frame 30, mc 0.963).
TEST(SyntheticTrackingRegression, TypeBSeed2ATurnedFaceTrackedFromTheFirstFullScan) {
  MINDER_REQUIRE_SHARED_DATA(dir, "detection/dlib_faces");
  expect_at_least(run(dir, track::SceneType::B, 2, {}), 0.98, 0.01);  // measured 0.996 / 0
}

// C seed 1: that face passes in front of a tracked one; with its own track, occlusion mode sees
// the crossing and no identity swaps (without candidate births: 2 switches).
TEST(SyntheticTrackingRegression, TypeCSeed1CrossingsWithCandidateBirths) {
  MINDER_REQUIRE_SHARED_DATA(dir, "detection/dlib_faces");
  expect_at_least(run(dir, track::SceneType::C, 1, {}), 0.95, 0.05);  // measured 0.995 / 0.016 (0.994 / 0.023 before the centred occlusion vote)
}

// C seed 2: the turned face 0 (2007_007763.jpg 381,89, a candidate-born track) passes behind
// another face at frames 55-78 and 205-235. In occlusion mode the paper's orientation bins
// steered its track upward (0.7 of the weight is the motion cue): 20 px above the face by frame
// 72, and 20 `off` track-frames (main: mc 0.981, fc 0.025). With the centred vote in occlusion
// mode it stays on the face's line: measured 0.989 / 0.000.
TEST(SyntheticTrackingRegression, TypeCSeed2TheFaceBehindKeepsItsLine) {
  MINDER_REQUIRE_SHARED_DATA(dir, "detection/dlib_faces");
  expect_at_least(run(dir, track::SceneType::C, 2, {}), 0.97, 0.01);
}

TEST(SyntheticTrackingRegression, TypeCSeed1CrossingsWithTheHaarRegionScan) {
  MINDER_REQUIRE_SHARED_DATA(dir, "detection/dlib_faces");
  track::TrackingStageParams p;
  p.region_detector = minder::core::DetectorMethod::haar;
  p.tracker.candidates.enabled = false;  // the path measured before candidate births (with them: fc 0.28, 8 switches)
  // measured mc 0.965-0.975, fc 0.038-0.045 (with the face-ellipse box convention)
  expect_at_least(run(dir, track::SceneType::C, 1, p), 0.95, 0.06);
}

}  // namespace
