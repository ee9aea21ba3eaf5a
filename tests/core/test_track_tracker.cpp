#include <minder/core/track/correlation_tracker.hpp>
#include <minder/core/track/particle_filter.hpp>
#include <minder/core/track/tracker.hpp>

#include <opencv2/imgproc.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <map>

namespace {

namespace track = minder::core::track;
using minder::core::Detection;
using minder::core::TrackState;

constexpr double kFps = 30.0;
constexpr float kRadius = 22.f;

struct Disc {
  cv::Point2f start;
  cv::Point2f velocity;  // px per frame
  int shade;
  bool striped;
  [[nodiscard]] cv::Point2f at(int k) const { return start + velocity * static_cast<float>(k); }
  [[nodiscard]] cv::Rect2f box(int k) const {
    const cv::Point2f c = at(k);
    return {c.x - kRadius, c.y - kRadius, 2 * kRadius, 2 * kRadius};
  }
};

// Grey frame with textured discs drawn back to front (the last disc is in front).
cv::Mat render(const std::vector<Disc>& discs, int k) {
  cv::Mat img(240, 320, CV_8UC1, cv::Scalar(90));
  cv::RNG rng(1234 + static_cast<std::uint64_t>(k));
  cv::Mat noise(img.size(), CV_8UC1);
  rng.fill(noise, cv::RNG::UNIFORM, 0, 12);
  img += noise;
  for (const auto& d : discs) {
    const cv::Point c(cvRound(d.at(k).x), cvRound(d.at(k).y));
    cv::circle(img, c, static_cast<int>(kRadius), cv::Scalar(d.shade), cv::FILLED);
    if (d.striped) {
      for (int dy = -16; dy <= 16; dy += 8) cv::line(img, c + cv::Point(-14, dy), c + cv::Point(14, dy), cv::Scalar(d.shade / 3), 2);
    } else {
      cv::circle(img, c, 9, cv::Scalar(255 - d.shade), 3);
    }
  }
  return img;
}

// Both discs are detected except while they are within 1.3 diameters of each other.
std::vector<Detection> detections(const std::vector<Disc>& discs, int k) {
  std::vector<Detection> out;
  const cv::Point2f d = discs[0].at(k) - discs[1].at(k);
  if (std::hypot(d.x, d.y) < 2.6f * kRadius) return out;
  for (const auto& disc : discs) out.push_back({disc.box(k), 0.9f});
  return out;
}

int nearest_track(const std::vector<minder::core::Track>& tracks, cv::Point2f p) {
  int id = 0;
  double best = 1e9;
  for (const auto& t : tracks) {
    const cv::Point2f c(t.box.x + t.box.width / 2, t.box.y + t.box.height / 2);
    const double dist = std::hypot(c.x - p.x, c.y - p.y);
    if (dist < best) {
      best = dist;
      id = t.id;
    }
  }
  return best < kRadius ? id : 0;
}

TEST(MultiFaceTracker, TwoCrossingDiscsKeepTheirIds) {
  const std::vector<Disc> discs{{{40, 120}, {3, 0}, 200, true}, {{280, 124}, {-3, 0}, 150, false}};
  track::TrackerParams params;
  params.seed = 7;
  track::MultiFaceTracker tracker(params);
  std::map<int, int> id_of_disc;
  for (int k = 0; k < 80; ++k) {
    tracker.update(render(discs, k), k / kFps, detections(discs, k));
    const auto tracks = tracker.tracks();
    if (k == 5) {
      ASSERT_EQ(tracks.size(), 2u);
      for (int i = 0; i < 2; ++i) id_of_disc[i] = nearest_track(tracks, discs[static_cast<std::size_t>(i)].at(k));
      ASSERT_NE(id_of_disc[0], 0);
      ASSERT_NE(id_of_disc[1], 0);
      ASSERT_NE(id_of_disc[0], id_of_disc[1]);
      EXPECT_EQ(tracks[0].state, TrackState::confirmed);
    }
  }
  // Frame 79: the discs crossed near frame 40 and are far apart again.
  const auto tracks = tracker.tracks();
  EXPECT_EQ(nearest_track(tracks, discs[0].at(79)), id_of_disc[0]);
  EXPECT_EQ(nearest_track(tracks, discs[1].at(79)), id_of_disc[1]);
  for (const auto& t : tracks) EXPECT_LE(t.id, 2) << "no track was born during the crossing";
}

TEST(MultiFaceTracker, IsDeterministicForASeed) {
  const std::vector<Disc> discs{{{40, 120}, {3, 0}, 200, true}, {{280, 124}, {-3, 0}, 150, false}};
  auto run = [&] {
    track::TrackerParams params;
    params.seed = 3;
    track::MultiFaceTracker tracker(params);
    for (int k = 0; k < 50; ++k) tracker.update(render(discs, k), k / kFps, detections(discs, k));
    return tracker.tracks();
  };
  const auto a = run();
  const auto b = run();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].id, b[i].id);
    EXPECT_EQ(a[i].box, b[i].box);
  }
}

TEST(MultiFaceTracker, BirthNeedsConfirmationAndDeathFollowsTimeUnseen) {
  const std::vector<Disc> one{{{100, 120}, {0, 0}, 200, true}};
  track::TrackerParams params;
  params.confirm_hits = 2;
  params.lost_after_s = 0.2;
  params.max_unseen_s = 0.5;
  track::MultiFaceTracker tracker(params);
  const cv::Mat empty(240, 320, CV_8UC1, cv::Scalar(90));
  tracker.update(render(one, 0), 0.0, {{one[0].box(0), 0.9f}});
  ASSERT_EQ(tracker.tracks().size(), 1u);
  EXPECT_EQ(tracker.tracks()[0].state, TrackState::tentative);
  tracker.update(render(one, 1), 1 / kFps, {{one[0].box(1), 0.9f}});
  EXPECT_EQ(tracker.tracks()[0].state, TrackState::confirmed);
  // The disc vanishes: the track goes occluded, then lost, then dies.
  std::vector<TrackState> seen;
  for (int k = 2; k < 30 && !tracker.tracks().empty(); ++k) {
    tracker.update(empty, k / kFps, {});
    if (!tracker.tracks().empty()) seen.push_back(tracker.tracks()[0].state);
  }
  EXPECT_TRUE(tracker.tracks().empty());
  ASSERT_FALSE(seen.empty());
  EXPECT_EQ(seen.front(), TrackState::occluded);
  EXPECT_EQ(seen.back(), TrackState::lost);
}

TEST(MultiFaceTracker, AVerifiedDetectionIsAConfirmedTrackOnItsFirstFrame) {
  const std::vector<Disc> two{{{80, 120}, {0, 0}, 200, true}, {{240, 120}, {0, 0}, 150, false}};
  const auto first_states = [&](const track::TrackerParams& params) {
    track::MultiFaceTracker tracker(params);
    // Disc 0 verified (the fused detector's faces), disc 1 from a single-stage method.
    tracker.update(render(two, 0), 0.0, {{two[0].box(0), 0.9f, true}, {two[1].box(0), 0.9f, false}});
    const auto tracks = tracker.tracks();
    std::map<int, TrackState> by_disc;
    for (int d = 0; d < 2; ++d)
      for (const auto& t : tracks)
        if (t.id == nearest_track(tracks, two[static_cast<std::size_t>(d)].at(0))) by_disc[d] = t.state;
    return by_disc;
  };
  track::TrackerParams params;
  params.confirm_hits = 2;
  const auto on = first_states(params);
  ASSERT_EQ(on.size(), 2u);
  EXPECT_EQ(on.at(0), TrackState::confirmed);
  EXPECT_EQ(on.at(1), TrackState::tentative);  // an unverified face must recur first
  params.confirm_verified = false;
  const auto off = first_states(params);
  ASSERT_EQ(off.size(), 2u);
  EXPECT_EQ(off.at(0), TrackState::tentative);
  EXPECT_EQ(off.at(1), TrackState::tentative);
}

TEST(MultiFaceTracker, PlausibleSpeedGateRefusesAJumpAcrossTheImage) {
  const std::vector<Disc> left{{{40, 120}, {0, 0}, 200, true}};
  const std::vector<Disc> right{{{280, 120}, {0, 0}, 200, true}};
  track::MultiFaceTracker tracker(track::TrackerParams{});
  for (int k = 0; k < 3; ++k) tracker.update(render(left, k), k / kFps, {{left[0].box(k), 0.9f}});
  const int id = tracker.tracks().at(0).id;
  // One frame later the same-looking face appears at the other side: a new track, not `id`.
  tracker.update(render(right, 3), 3 / kFps, {{right[0].box(3), 0.9f}});
  const auto tracks = tracker.tracks();
  ASSERT_EQ(tracks.size(), 2u);
  EXPECT_EQ(nearest_track(tracks, left[0].at(0)), id);
  EXPECT_NE(nearest_track(tracks, right[0].at(0)), id);
}

TEST(ParticleFilter, FollowsAMovingDiscWithoutDetections) {
  const std::vector<Disc> one{{{60, 100}, {2.5f, 1.0f}, 210, true}};
  // The filter's own cues: with the silence bridge on (test_track_silence_bridge.cpp) the box
  // would trail the disc by its motion between the reset and the bridge's first frame.
  track::ParticleFilterParams params;
  params.bridge_gain = 0.0;
  auto pf = track::make_particle_filter(params, 11);
  pf->reset(render(one, 0), one[0].box(0), 0.0);
  for (int k = 1; k <= 40; ++k) {
    const auto est = pf->step(render(one, k), k / kFps, false);
    ASSERT_TRUE(est.has_value());
  }
  const auto snap = pf->snapshot();
  const cv::Point2f c(snap.box.x + snap.box.width / 2, snap.box.y + snap.box.height / 2);
  EXPECT_LT(std::hypot(c.x - one[0].at(40).x, c.y - one[0].at(40).y), 6.0);
  EXPECT_GT(snap.velocity.x, 40.f);  // 2.5 px/frame = 75 px/s
  EXPECT_GE(snap.passes, 2);
  EXPECT_FALSE(snap.particles.empty());
}

TEST(ParticleFilter, VelocityIsMeasuredOnTheDetectionCorrectedPosition) {
  const std::vector<Disc> still{{{150, 120}, {0, 0}, 210, true}};
  auto pf = track::make_particle_filter(track::ParticleFilterParams{}, 3);
  pf->reset(render(still, 0), still[0].box(0), 0.0);
  int k = 1;
  for (; k <= 10; ++k) ASSERT_TRUE(pf->step(render(still, k), k / kFps, false));
  // The filter still sees the face where it was; the detector says it moved 12 px right.
  ASSERT_TRUE(pf->step(render(still, k), k / kFps, false));
  const float filtered = pf->snapshot().velocity.x;
  const cv::Rect2f moved = still[0].box(k) + cv::Point2f(12, 0);
  pf->correct(render(still, k), moved, k / kFps);
  // The frame's velocity is measured again on the corrected centre: 0.8 of 12 px more in one
  // frame, with weight 0.4, adds about 115 px/s to what the filter's own estimate gave.
  EXPECT_GT(pf->snapshot().velocity.x - filtered, 60.f);
}

TEST(Csrt, FollowsAMovingDiscWithoutDetections) {
  const std::vector<Disc> one{{{60, 100}, {2.5f, 1.0f}, 210, true}};
  auto csrt = track::make_correlation_tracker(track::CorrelationParams{});
  csrt->reset(render(one, 0), one[0].box(0), 0.0);
  for (int k = 1; k <= 40; ++k) {
    const auto est = csrt->step(render(one, k), k / kFps, false);
    ASSERT_TRUE(est.has_value());
    EXPECT_TRUE(est->visible) << "frame " << k;
  }
  const auto snap = csrt->snapshot();
  const cv::Point2f c(snap.box.x + snap.box.width / 2, snap.box.y + snap.box.height / 2);
  EXPECT_LT(std::hypot(c.x - one[0].at(40).x, c.y - one[0].at(40).y), 6.0);
  EXPECT_GT(snap.velocity.x, 40.f);  // 2.5 px/frame = 75 px/s
  EXPECT_GT(csrt->appearance_at(render(one, 40), one[0].box(40)), 0.8);
}

TEST(Csrt, WithARetrainThresholdOnlyADisagreeingDetectionMovesTheBox) {
  const std::vector<Disc> one{{{150, 120}, {0, 0}, 210, true}};
  track::CorrelationParams params;
  params.retrain_below_iou = 0.7;
  auto csrt = track::make_correlation_tracker(params);
  csrt->reset(render(one, 0), one[0].box(0), 0.0);
  ASSERT_TRUE(csrt->step(render(one, 1), 1 / kFps, false));
  const cv::Rect2f before = csrt->snapshot().box;
  // Two pixels off: the filter and the detector agree, nothing is retrained.
  csrt->correct(render(one, 1), before + cv::Point2f(2, 0), 1 / kFps);
  EXPECT_FLOAT_EQ(csrt->snapshot().box.x, before.x);
  // Thirty pixels off: the box moves 0.8 of the way and the filter is retrained there.
  csrt->correct(render(one, 1), before + cv::Point2f(30, 0), 1 / kFps);
  EXPECT_NEAR(csrt->snapshot().box.x, before.x + 24.f, 0.5f);
}

}  // namespace
