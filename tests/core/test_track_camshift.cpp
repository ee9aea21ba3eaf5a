#include <minder/core/detect/skin_rules.hpp>
#include <minder/core/track/camshift.hpp>
#include <minder/core/track/tracker.hpp>

#include <opencv2/imgproc.hpp>

#include <gtest/gtest.h>

namespace {

namespace track = minder::core::track;

// BGR (140, 160, 200): U = -14.6, V = 26.6, inside the UV nonlinear rule; HSV saturation 76.
const cv::Scalar kSkin(140, 160, 200);
// Blue-green (200, 160, 40): V < 0 and U > 0, outside the rule; same kind of saturation.
const cv::Scalar kNotSkin(200, 160, 40);

cv::Mat scene(cv::Point centre, const cv::Scalar& colour) {
  cv::Mat img(240, 320, CV_8UC3, cv::Scalar(60, 90, 60));
  cv::ellipse(img, cv::RotatedRect(cv::Point2f(centre), cv::Size2f(50, 64), 0), colour, cv::FILLED);
  return img;
}

cv::Rect2f box_at(cv::Point c) { return {c.x - 25.f, c.y - 32.f, 50.f, 64.f}; }

TEST(Camshift, ColoursOfTheTestAreOnEitherSideOfTheSkinRule) {
  EXPECT_TRUE(minder::core::is_skin(minder::core::SkinRule::uv_nonlinear, 140, 160, 200));
  EXPECT_FALSE(minder::core::is_skin(minder::core::SkinRule::uv_nonlinear, 200, 160, 40));
}

TEST(Camshift, FollowsASkinBlob) {
  auto cs = track::make_camshift_tracker(track::CamshiftParams{});
  cv::Point c(100, 120);
  cs->reset(scene(c, kSkin), box_at(c), 0.0);
  for (int k = 1; k <= 20; ++k) {
    c += cv::Point(4, 1);
    const auto est = cs->step(scene(c, kSkin), k / 30.0, false);
    ASSERT_TRUE(est.has_value()) << "frame " << k;
    EXPECT_NEAR(est->box.x + est->box.width / 2, c.x, 3.0);
    EXPECT_NEAR(est->box.y + est->box.height / 2, c.y, 3.0);
  }
}

TEST(Camshift, HandsBackToDetectionWhenTheSkinRuleFails) {
  auto cs = track::make_camshift_tracker(track::CamshiftParams{});
  const cv::Point c(150, 120);
  cs->reset(scene(c, kSkin), box_at(c), 0.0);
  ASSERT_TRUE(cs->step(scene(c, kSkin), 1 / 30.0, false).has_value());
  // Same shape, same place, no longer skin-coloured: the tracker gives the face up.
  EXPECT_FALSE(cs->step(scene(c, kNotSkin), 2 / 30.0, false).has_value());
}

TEST(Camshift, TrackerStopsFollowingAHandedBackTrackUntilADetectionRevivesIt) {
  track::TrackerParams params;
  params.method = track::TrackerMethod::camshift;
  track::MultiFaceTracker tracker(params);
  const cv::Point c(150, 120);
  tracker.update(scene(c, kSkin), 0.0, {{box_at(c), 0.9f}});
  tracker.update(scene(c, kSkin), 1 / 30.0, {{box_at(c), 0.9f}});
  ASSERT_EQ(tracker.tracks().size(), 1u);
  const int id = tracker.tracks()[0].id;
  tracker.update(scene(c, kNotSkin), 2 / 30.0, {});
  ASSERT_EQ(tracker.snapshot().tracks.size(), 1u);
  EXPECT_FALSE(tracker.snapshot().tracks[0].following);
  EXPECT_EQ(tracker.tracks()[0].state, minder::core::TrackState::occluded);
  // The detector finds the face again: same id, followed again.
  tracker.update(scene(c, kSkin), 3 / 30.0, {{box_at(c), 0.9f}});
  ASSERT_EQ(tracker.tracks().size(), 1u);
  EXPECT_EQ(tracker.tracks()[0].id, id);
  EXPECT_TRUE(tracker.snapshot().tracks[0].following);
  EXPECT_EQ(tracker.tracks()[0].state, minder::core::TrackState::confirmed);
}

}  // namespace
