// Births from detector candidates (CandidateBirthParams): a face only the permissive path sees
// becomes a track by persistence, a candidate that does not recur never does, and candidates
// never duplicate a live track. The scene is a textured disc the particle filter can follow.
#include <minder/core/track/tracker.hpp>

#include <opencv2/imgproc.hpp>

#include <gtest/gtest.h>

#include <algorithm>

namespace {

namespace track = minder::core::track;
using minder::core::Detection;
using minder::core::Track;
using minder::core::TrackState;

constexpr double kFps = 30.0;
constexpr float kSide = 44.f;

cv::Point2f disc_centre(int k) { return {80.f + 2.f * static_cast<float>(k), 110.f}; }

cv::Rect2f disc_box(int k) {
  const cv::Point2f c = disc_centre(k);
  return {c.x - kSide / 2, c.y - kSide / 2, kSide, kSide};
}

// Grey frame with one striped disc moving right 2 px per frame.
cv::Mat frame(int k) {
  cv::Mat img(240, 320, CV_8UC1, cv::Scalar(90));
  const cv::Point c(cvRound(disc_centre(k).x), cvRound(disc_centre(k).y));
  cv::circle(img, c, static_cast<int>(kSide / 2), cv::Scalar(200), cv::FILLED);
  for (int dy = -16; dy <= 16; dy += 8) cv::line(img, c + cv::Point(-14, dy), c + cv::Point(14, dy), cv::Scalar(60), 2);
  return img;
}

std::vector<Track> confirmed(const std::vector<Track>& tracks) {
  std::vector<Track> out;
  std::copy_if(tracks.begin(), tracks.end(), std::back_inserter(out),
               [](const Track& t) { return t.state == TrackState::confirmed || t.state == TrackState::occluded; });
  return out;
}

TEST(CandidateBirths, AFaceSeenOnlyAsACandidateIsBornAfterConfirmHitsAndFollowed) {
  track::TrackerParams params;
  track::MultiFaceTracker tracker(params);
  const int needed = params.candidates.confirm_hits;
  for (int k = 0; k < 60; ++k) {
    tracker.update(frame(k), k / kFps, {}, {}, {{disc_box(k), 0.5f}});
    const auto snap = tracker.snapshot();
    ASSERT_EQ(snap.tracks.size(), 1u) << "frame " << k;  // one track, never a second one
    const auto& t = snap.tracks[0];
    EXPECT_EQ(t.track.id, 1);
    if (k + 1 < needed) {
      EXPECT_EQ(t.track.state, TrackState::tentative) << "frame " << k;
      EXPECT_TRUE(t.provisional);
    } else {
      EXPECT_EQ(t.track.state, TrackState::confirmed) << "frame " << k;
      EXPECT_FALSE(t.provisional);
    }
  }
  const auto t = tracker.tracks().front();
  const cv::Point2f c(t.box.x + t.box.width / 2, t.box.y + t.box.height / 2);
  EXPECT_LT(cv::norm(c - disc_centre(59)), 5.0);
}

TEST(CandidateBirths, ACandidateThatDoesNotRecurIsNeverConfirmed) {
  // Where no face is: a still false candidate on every 10th frame (a full scan's), for 5 s.
  const cv::Rect2f ghost{220, 40, 40, 40};
  track::MultiFaceTracker tracker(track::TrackerParams{});
  bool ever_live = false;
  for (int k = 0; k < 150; ++k) {
    const std::vector<Detection> cands = k % 10 == 0 ? std::vector<Detection>{{ghost, 0.5f}} : std::vector<Detection>{};
    tracker.update(frame(0), k / kFps, {}, {}, cands);
    EXPECT_TRUE(confirmed(tracker.tracks()).empty()) << "frame " << k;
    ever_live = ever_live || !tracker.tracks().empty();
  }
  EXPECT_TRUE(ever_live);  // it was tried as a provisional track, and dropped each time
  EXPECT_TRUE(tracker.tracks().empty());
}

TEST(CandidateBirths, AGapLongerThanMaxGapDropsAProvisionalTrack) {
  track::TrackerParams params;
  params.candidates.confirm_hits = 4;
  params.candidates.max_gap_s = 0.1;  // 3 frames at 30 fps
  track::MultiFaceTracker tracker(params);
  // Seen on frames 0, 1, 2, then 6 (a gap of 4 frames): never 4 hits in a row.
  for (int k = 0; k < 12; ++k) {
    const bool seen = k <= 2 || k == 6;
    tracker.update(frame(k), k / kFps, {}, {}, seen ? std::vector<Detection>{{disc_box(k), 0.5f}} : std::vector<Detection>{});
    EXPECT_TRUE(confirmed(tracker.tracks()).empty()) << "frame " << k;
  }
  // The frame-6 sighting started a new provisional track: the first one's id is not reused.
  EXPECT_EQ(tracker.snapshot().next_id, 3);
}

TEST(CandidateBirths, ADetectionMakesAProvisionalTrackAnOrdinaryOne) {
  track::TrackerParams params;
  params.confirm_hits = 2;
  params.candidates.confirm_hits = 10;
  track::MultiFaceTracker tracker(params);
  tracker.update(frame(0), 0.0, {}, {}, {{disc_box(0), 0.5f}});
  ASSERT_TRUE(tracker.snapshot().tracks.at(0).provisional);
  tracker.update(frame(1), 1 / kFps, {{disc_box(1), 0.9f}});
  const auto snap = tracker.snapshot();
  ASSERT_EQ(snap.tracks.size(), 1u);
  EXPECT_EQ(snap.tracks[0].track.state, TrackState::confirmed);
  EXPECT_FALSE(snap.tracks[0].provisional);
}

TEST(CandidateBirths, CandidatesCorrectALiveTrackAndNeverDuplicateIt) {
  track::MultiFaceTracker tracker(track::TrackerParams{});
  tracker.update(frame(0), 0.0, {{disc_box(0), 0.9f}});
  tracker.update(frame(1), 1 / kFps, {{disc_box(1), 0.9f}});
  for (int k = 2; k < 30; ++k) tracker.update(frame(k), k / kFps, {}, {}, {{disc_box(k), 0.5f}});
  const auto snap = tracker.snapshot();
  ASSERT_EQ(snap.tracks.size(), 1u);
  EXPECT_EQ(snap.tracks[0].track.state, TrackState::confirmed);
  EXPECT_DOUBLE_EQ(snap.tracks[0].last_detected_t, 29 / kFps);
}

// Six sightings (candidates, or detections with `detected`), then 20 silent frames: the track's
// boxes on the silent frames.
std::vector<cv::Rect2f> silent_boxes(double bridge_gain, bool detected) {
  track::TrackerParams params;
  params.pf.bridge_gain = bridge_gain;
  track::MultiFaceTracker tracker(params);
  std::vector<cv::Rect2f> boxes;
  for (int k = 0; k < 26; ++k) {
    const std::vector<Detection> seen = k < 6 ? std::vector<Detection>{{disc_box(k), 0.9f}} : std::vector<Detection>{};
    if (detected) tracker.update(frame(k), k / kFps, seen);
    else tracker.update(frame(k), k / kFps, {}, {}, seen);
    if (k >= 6 && !tracker.tracks().empty()) boxes.push_back(tracker.tracks().front().box);
  }
  return boxes;
}

TEST(CandidateBirths, ATrackOnlyCandidatesHaveSeenIsNotCarriedByTheBridge) {
  // The control: on a detected track the bridge changes the silent frames' boxes.
  ASSERT_NE(silent_boxes(0.8, true), silent_boxes(0.0, true));
  // A track confirmed by candidates alone runs exactly as with the bridge off.
  const auto with = silent_boxes(0.8, false);
  EXPECT_EQ(with.size(), 20u);
  EXPECT_EQ(with, silent_boxes(0.0, false));
}

TEST(CandidateBirths, ADetectionGivesACandidateBornTrackTheBridge) {
  const auto run = [](double bridge_gain) {
    track::TrackerParams params;
    params.pf.bridge_gain = bridge_gain;
    track::MultiFaceTracker tracker(params);
    for (int k = 0; k < 5; ++k) tracker.update(frame(k), k / kFps, {}, {}, {{disc_box(k), 0.5f}});
    tracker.update(frame(5), 5 / kFps, {{disc_box(5), 0.9f}});
    std::vector<cv::Rect2f> boxes;
    for (int k = 6; k < 26; ++k) {
      tracker.update(frame(k), k / kFps, {});
      boxes.push_back(tracker.tracks().at(0).box);
    }
    return boxes;
  };
  EXPECT_NE(run(0.8), run(0.0));
}

TEST(CandidateBirths, DisabledCandidatesAreIgnored) {
  track::TrackerParams params;
  params.candidates.enabled = false;
  track::MultiFaceTracker tracker(params);
  for (int k = 0; k < 20; ++k) tracker.update(frame(k), k / kFps, {}, {}, {{disc_box(k), 0.5f}});
  EXPECT_TRUE(tracker.tracks().empty());
}

}  // namespace
