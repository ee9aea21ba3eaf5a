// Track management around detector support: detections that may only confirm live tracks, and
// the loss of a track no detection has confirmed for `max_undetected_s`.
#include <minder/core/track/tracker.hpp>

#include <opencv2/imgproc.hpp>

#include <gtest/gtest.h>

namespace {

namespace track = minder::core::track;
using minder::core::Detection;
using minder::core::TrackState;

constexpr double kFps = 30.0;
const cv::Rect2f kFace{100, 80, 44, 44};

// A still, textured disc the particle filter keeps finding: it stays "seen" without detections.
cv::Mat frame() {
  cv::Mat img(240, 320, CV_8UC1, cv::Scalar(90));
  const cv::Point c(122, 102);
  cv::circle(img, c, 22, cv::Scalar(200), cv::FILLED);
  for (int dy = -16; dy <= 16; dy += 8) cv::line(img, c + cv::Point(-14, dy), c + cv::Point(14, dy), cv::Scalar(60), 2);
  return img;
}

TEST(MultiFaceTracker, SupportDetectionsNeverStartATrackButConfirmALiveOne) {
  track::MultiFaceTracker tracker(track::TrackerParams{});
  const cv::Mat img = frame();
  for (int k = 0; k < 5; ++k) tracker.update(img, k / kFps, {}, {{kFace, 0.9f}});
  EXPECT_TRUE(tracker.tracks().empty());
  tracker.update(img, 5 / kFps, {{kFace, 0.9f}});
  tracker.update(img, 6 / kFps, {{kFace, 0.9f}});
  for (int k = 7; k < 20; ++k) tracker.update(img, k / kFps, {}, {{kFace, 0.9f}});
  const auto snap = tracker.snapshot();
  ASSERT_EQ(snap.tracks.size(), 1u);
  EXPECT_DOUBLE_EQ(snap.tracks[0].last_detected_t, 19 / kFps);
  EXPECT_EQ(snap.tracks[0].hits, 2 + 13);
}

// Confirmed on frames 0-1, then never detected for `frames` frames; returns the states seen.
std::vector<TrackState> states_without_detections(track::MultiFaceTracker& tracker, int frames) {
  const cv::Mat img = frame();
  tracker.update(img, 0.0, {{kFace, 0.9f}});
  tracker.update(img, 1 / kFps, {{kFace, 0.9f}});
  std::vector<TrackState> out;
  for (int k = 2; k < 2 + frames; ++k) {
    tracker.update(img, k / kFps, {});
    if (!tracker.tracks().empty()) out.push_back(tracker.tracks()[0].state);
  }
  return out;
}

TEST(MultiFaceTracker, ByDefaultTheTrackersOwnSightingsKeepATrack) {
  track::MultiFaceTracker tracker(track::TrackerParams{});
  const auto states = states_without_detections(tracker, 60);
  ASSERT_EQ(states.size(), 60u);
  EXPECT_EQ(states.back(), TrackState::confirmed);
}

TEST(MultiFaceTracker, ATrackNoDetectionConfirmsIsLostAfterMaxUndetected) {
  track::TrackerParams params;
  params.max_undetected_s = 0.5;
  track::MultiFaceTracker tracker(params);
  const auto states = states_without_detections(tracker, 30);
  ASSERT_EQ(states.size(), 30u);
  EXPECT_EQ(states[10], TrackState::confirmed);  // 0.4 s after the last detection
  EXPECT_EQ(states[20], TrackState::lost);       // 0.73 s
  // A detection brings it back under its id.
  tracker.update(frame(), 32 / kFps, {{kFace, 0.9f}});
  ASSERT_EQ(tracker.tracks().size(), 1u);
  EXPECT_EQ(tracker.tracks()[0].id, 1);
  EXPECT_EQ(tracker.tracks()[0].state, TrackState::confirmed);
}

}  // namespace
