// The detector-silence bridge (silence_bridge.hpp) alone, and inside the particle filter: a
// textured face-sized patch moves over a noisy background while no detection comes.
#include <minder/core/track/particle_filter.hpp>
#include <minder/core/track/silence_bridge.hpp>

#include <opencv2/imgproc.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace {

namespace track = minder::core::track;

constexpr float kW = 40.f;
constexpr float kH = 48.f;

cv::Point2f centre_at(int k) { return {80.f + 2.5f * static_cast<float>(k), 110.f + 1.f * static_cast<float>(k)}; }
cv::Rect2f box_at(int k) { return {centre_at(k).x - kW / 2, centre_at(k).y - kH / 2, kW, kH}; }
cv::Point2f centre(const cv::Rect2f& r) { return {r.x + r.width / 2, r.y + r.height / 2}; }

// Grey frame: fresh background noise each frame, the same blocky texture inside the patch.
cv::Mat render(int k) {
  cv::Mat img(240, 320, CV_8UC1, cv::Scalar(100));
  cv::Mat noise(img.size(), CV_8UC1);
  cv::RNG(500 + static_cast<std::uint64_t>(k)).fill(noise, cv::RNG::UNIFORM, 0, 20);
  img += noise;
  cv::Mat texture(6, 5, CV_8UC1);
  cv::RNG(7).fill(texture, cv::RNG::UNIFORM, 20, 255);
  cv::resize(texture, texture, cv::Size(static_cast<int>(kW), static_cast<int>(kH)), 0, 0, cv::INTER_NEAREST);
  const cv::Rect r(box_at(k));
  texture(cv::Rect(0, 0, r.width, r.height)).copyTo(img(r));
  return img;
}

double centre_error(const cv::Rect2f& box, int k) {
  const cv::Point2f d = centre(box) - centre_at(k);
  return std::hypot(d.x, d.y);
}

// First sampled on frame 1 at frame 0's box, the filter trails the patch by one frame's 2.7 px.
TEST(SilenceBridge, FollowsThePatchFromTheRememberedDetection) {
  track::SilenceBridge bridge;
  bridge.remember(render(0), box_at(0));
  for (int k = 1; k <= 60; ++k) {
    const auto found = bridge.follow(render(k));
    ASSERT_TRUE(found.has_value()) << "frame " << k;
    EXPECT_LT(centre_error(*found, k), 4.0) << "frame " << k;
    EXPECT_FLOAT_EQ(found->width, kW);  // the remembered size
  }
}

TEST(SilenceBridge, HasNothingToFollowWithoutADetection) {
  track::SilenceBridge bridge;
  EXPECT_FALSE(bridge.follow(render(1)).has_value());
  bridge.remember(render(0), box_at(0));
  bridge.forget();
  EXPECT_FALSE(bridge.follow(render(1)).has_value());
}

TEST(SilenceBridge, RefusesABoxOutsideTheImage) {
  track::SilenceBridge bridge;
  bridge.remember(render(0), {400, 300, 40, 40});
  EXPECT_FALSE(bridge.follow(render(1)).has_value());
}

// The particle filter on 60 silent frames after one detection, with and without the bridge.
struct SilentRun {
  double centre_error = 0.0;
  cv::Size2f size;
  bool visible = true;
};

SilentRun run_silent(double bridge_gain, double bridge_after_s = 0.0) {
  track::ParticleFilterParams p;
  p.scale_noise = 0.03;  // the particles jitter the scale (off by default), so the bridge has a size to hold
  p.bridge_gain = bridge_gain;
  p.bridge_after_s = bridge_after_s;
  auto pf = track::make_particle_filter(p, 5);
  pf->reset(render(0), box_at(0), 0.0);
  SilentRun r;
  for (int k = 1; k <= 60; ++k) {
    const auto est = pf->step(render(k), k / 30.0, false);
    if (!est) return r;
    r.visible = r.visible && est->visible;
  }
  const auto snap = pf->snapshot();
  r.centre_error = centre_error(snap.box, 60);
  r.size = snap.box.size();
  return r;
}

TEST(ParticleFilterBridge, CarriesTheBoxThroughSilenceAtTheDetectedSize) {
  const SilentRun r = run_silent(0.8);
  EXPECT_LT(r.centre_error, 4.0);
  EXPECT_FLOAT_EQ(r.size.width, kW);   // scale held: no detection measured a new one
  EXPECT_FLOAT_EQ(r.size.height, kH);
  EXPECT_TRUE(r.visible);
}

// The filter samples the first silent frame even when it corrects only from bridge_after_s on:
// sampled on frame 4 at frame 0's box it would learn the background 11 px behind the patch and
// hold the box that far back for the whole silence (David, frames 146-171).
TEST(ParticleFilterBridge, ALateCorrectionStillTrailsByOneFrameOnly) {
  const SilentRun r = run_silent(0.8, 0.1);
  EXPECT_LT(r.centre_error, 4.0);
  EXPECT_TRUE(r.visible);
}

TEST(ParticleFilterBridge, WithoutItTheParticlesSetTheSize) {
  // The control: with the bridge off the size is the particles' weighted mean, not held.
  const SilentRun r = run_silent(0.0);
  EXPECT_FALSE(r.size.width == kW && r.size.height == kH);
}

TEST(ParticleFilter, ADetectionPullsTheSizeLessThanThePosition) {
  track::ParticleFilterParams p;
  p.detection_gain = 0.8;
  p.detection_size_gain = 0.25;
  auto pf = track::make_particle_filter(p, 5);
  pf->reset(render(0), box_at(0), 0.0);
  const cv::Rect2f before = pf->snapshot().box;
  const cv::Rect2f det(before.x + 10, before.y, before.width * 2, before.height * 2);
  pf->correct(render(0), det, 0.0);
  const cv::Rect2f after = pf->snapshot().box;
  EXPECT_NEAR(after.width, before.width * 1.25, 1e-3);
  EXPECT_NEAR(after.height, before.height * 1.25, 1e-3);
  EXPECT_NEAR(centre(after).x, centre(before).x + 0.8 * (centre(det).x - centre(before).x), 1e-3);
}

}  // namespace
