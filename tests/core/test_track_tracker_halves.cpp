// MultiFaceTracker::advance followed by apply_detections is update(), exactly: the tracking stage
// runs detection beside advance and applies the detections afterwards, and its results must be
// those of the single call. Faces drawn on a textured frame, detections on every third frame
// (so the steps between them run on the trackers alone), a face that leaves (death) and one
// that arrives late (birth).
#include <minder/core/source/drawn_face.hpp>
#include <minder/core/track/tracker.hpp>

#include <opencv2/imgproc.hpp>

#include <gtest/gtest.h>

namespace {

namespace core = minder::core;
namespace track = minder::core::track;
using core::Detection;

constexpr int kFaces = 4;
constexpr int kSize = 60;

cv::Point face_centre(int i, int k) { return {70 + 150 * (i % 2) + 2 * k, 80 + 140 * (i / 2) + (i % 2 ? -k : k)}; }

// Face 3 arrives at frame 12; face 0 is gone from frame 30 on.
bool shown(int i, int k) { return !(i == 3 && k < 12) && !(i == 0 && k >= 30); }

cv::Mat frame(int k) {
  cv::Mat img(360, 480, CV_8UC3);
  cv::RNG rng(11);
  rng.fill(img, cv::RNG::UNIFORM, 50, 120);
  cv::GaussianBlur(img, img, {0, 0}, 2.0);
  for (int i = 0; i < kFaces; ++i)
    if (shown(i, k)) core::draw_face(img, face_centre(i, k), kSize);
  return img;
}

std::vector<Detection> detections(int k) {
  std::vector<Detection> out;
  if (k % 3 != 0) return out;
  for (int i = 0; i < kFaces; ++i)
    if (shown(i, k)) {
      const cv::Point c = face_centre(i, k);
      out.push_back({cv::Rect2f(c.x - kSize / 2.f, c.y - kSize / 2.f, kSize, kSize), 0.9f});
    }
  return out;
}

}  // namespace

TEST(MultiFaceTrackerHalves, AdvanceThenApplyDetectionsIsUpdate) {
  track::TrackerParams params;
  params.seed = 5;
  track::MultiFaceTracker whole(params), halves(params);
  std::size_t most_tracks = 0;
  for (int k = 0; k < 60; ++k) {
    SCOPED_TRACE("frame " + std::to_string(k));
    const cv::Mat image = frame(k);
    const double t = k / 30.0;
    whole.update(image, t, detections(k));
    halves.advance(image, t);
    halves.apply_detections(image, t, detections(k));

    const track::TrackerSnapshot a = whole.snapshot(), b = halves.snapshot();
    EXPECT_EQ(a.next_id, b.next_id);
    EXPECT_EQ(a.frames, b.frames);
    ASSERT_EQ(a.tracks.size(), b.tracks.size());
    most_tracks = std::max(most_tracks, a.tracks.size());
    for (std::size_t i = 0; i < a.tracks.size(); ++i) {
      const track::TrackSnapshot &s = a.tracks[i], &u = b.tracks[i];
      EXPECT_EQ(s.track.id, u.track.id);
      EXPECT_EQ(s.track.state, u.track.state);
      EXPECT_EQ(s.track.box, u.track.box);
      EXPECT_EQ(s.track.velocity, u.track.velocity);
      EXPECT_EQ(s.track.score, u.track.score);
      EXPECT_EQ(s.target.box, u.target.box);
      EXPECT_EQ(s.hits, u.hits);
      EXPECT_EQ(s.last_seen_t, u.last_seen_t);
      EXPECT_EQ(s.following, u.following);
    }
  }
  // Not a comparison of empty trackers: all four faces were followed at once, and the ids went
  // past them (the late face was born after the first three).
  EXPECT_GE(most_tracks, 4u);
  EXPECT_GE(whole.snapshot().next_id, 5);
}
