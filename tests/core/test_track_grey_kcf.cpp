// GreyKcf (grey_kcf.hpp) against OpenCV's KCF with the grey features the silence bridge used
// before: a textured patch moves over fresh background noise, both filters follow it from the
// same start box. Also: the answer does not depend on the frame around the window, and a
// vanished patch is reported as lost.
#include <minder/core/track/grey_kcf.hpp>

#include <opencv2/imgproc.hpp>
#include <opencv2/tracking.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace {

namespace track = minder::core::track;

struct Scene {
  cv::Size frame{320, 240};
  cv::Size patch{40, 48};
  cv::Point2f start{80.f, 110.f};
  cv::Point2f step{2.5f, 1.f};

  [[nodiscard]] cv::Point2f centre_at(int k) const { return start + step * static_cast<float>(k); }
  [[nodiscard]] cv::Rect box_at(int k) const {
    const cv::Point2f c = centre_at(k);
    return {cvRound(c.x - patch.width / 2.f), cvRound(c.y - patch.height / 2.f), patch.width, patch.height};
  }
  // Grey frame: fresh background noise each frame, the same blocky texture inside the patch.
  [[nodiscard]] cv::Mat render(int k, bool with_patch = true) const {
    cv::Mat img(frame, CV_8UC1, cv::Scalar(100));
    cv::Mat noise(img.size(), CV_8UC1);
    cv::RNG(500 + static_cast<std::uint64_t>(k)).fill(noise, cv::RNG::UNIFORM, 0, 20);
    img += noise;
    if (!with_patch) return img;
    cv::Mat texture(6, 5, CV_8UC1);
    cv::RNG(7).fill(texture, cv::RNG::UNIFORM, 20, 255);
    cv::resize(texture, texture, patch, 0, 0, cv::INTER_NEAREST);
    texture.copyTo(img(box_at(k)));
    return img;
  }
};

cv::Point2d centre(const cv::Rect& r) { return {r.x + r.width / 2.0, r.y + r.height / 2.0}; }

// Both filters over `frames` frames; fails the test where their centres differ by more than
// `tolerance_px` (measured: identical boxes where both windows have the same size).
void expect_like_opencv_kcf(const Scene& scene, int frames, double tolerance_px) {
  cv::TrackerKCF::Params params;
  params.desc_pca = cv::TrackerKCF::GRAY;
  params.desc_npca = cv::TrackerKCF::GRAY;
  params.compressed_size = 1;
  params.detect_thresh = 0.2f;
  const cv::Ptr<cv::Tracker> reference = cv::TrackerKCF::create(params);
  cv::Mat bgr;
  cv::cvtColor(scene.render(0), bgr, cv::COLOR_GRAY2BGR);
  reference->init(bgr, scene.box_at(0));
  track::GreyKcfParams own_params;
  own_params.min_response = 0.2;
  track::GreyKcf own(scene.box_at(0), own_params);
  for (int k = 1; k <= frames; ++k) {
    const cv::Mat grey = scene.render(k);
    cv::cvtColor(grey, bgr, cv::COLOR_GRAY2BGR);
    cv::Rect expected;
    ASSERT_TRUE(reference->update(bgr, expected)) << "frame " << k;
    const std::optional<cv::Rect> found = own.update(grey);
    ASSERT_TRUE(found.has_value()) << "frame " << k;
    const cv::Point2d d = centre(*found) - centre(expected);
    EXPECT_LE(std::hypot(d.x, d.y), tolerance_px) << "frame " << k;
    EXPECT_EQ(found->size(), scene.patch) << "frame " << k;
  }
  // And it is on the patch: agreeing with the reference is not agreeing on a lost target.
  const cv::Point2f last = scene.centre_at(frames);
  const std::optional<cv::Rect> final_box = own.update(scene.render(frames + 1));
  ASSERT_TRUE(final_box.has_value());
  EXPECT_LT(std::hypot(centre(*final_box).x - (last.x + scene.step.x), centre(*final_box).y - (last.y + scene.step.y)),
            4.0);
}

TEST(GreyKcf, FollowsAMovingPatchLikeOpenCvKcf) {
  expect_like_opencv_kcf(Scene{}, 60, 0.0);
}

TEST(GreyKcf, FollowsALargePatchAtHalfResolutionLikeOpenCvKcf) {
  Scene scene;  // 90 x 100 = 9000 px > max_patch_area: both filters work on halved windows
  scene.patch = {90, 100};
  scene.start = {70.f, 120.f};
  scene.step = {2.f, -0.5f};
  expect_like_opencv_kcf(scene, 50, 0.0);
}

TEST(GreyKcf, FollowsLikeOpenCvKcfWithARoundedWindow) {
  Scene scene;  // OpenCV's window is 82 x 98 (41 = prime, 49 = 7 x 7); this one is 81 x 100
  scene.patch = {41, 49};
  // An odd window puts the label's peak between two pixels: the answers differ by up to 2 px
  // on some frames, but neither filter drifts off the patch.
  expect_like_opencv_kcf(scene, 60, 2.0);
}

TEST(GreyKcf, AnswersTheSameInsideALargerFrame) {
  // Only the window around the target is read: the same pixels inside a larger frame (at an even
  // offset, so a halved window samples the same pixel pairs) give the same boxes, shifted.
  Scene scene;
  scene.patch = {90, 100};
  scene.start = {70.f, 120.f};
  const cv::Point offset(160, 96);
  track::GreyKcf small(scene.box_at(0));
  track::GreyKcf large(scene.box_at(0) + offset);
  for (int k = 1; k <= 30; ++k) {
    const cv::Mat frame = scene.render(k);
    cv::Mat wide(frame.rows + 2 * offset.y, frame.cols + 2 * offset.x, CV_8UC1, cv::Scalar(30));
    frame.copyTo(wide(cv::Rect(offset, frame.size())));
    const std::optional<cv::Rect> a = small.update(frame);
    const std::optional<cv::Rect> b = large.update(wide);
    ASSERT_TRUE(a && b) << "frame " << k;
    // Near the border the small frame pads by repetition where the wide one has real pixels;
    // this sequence keeps the window inside the small frame.
    EXPECT_EQ(*a + offset, *b) << "frame " << k;
  }
}

TEST(GreyKcf, GreyAndColourFramesGiveTheSameBoxes) {
  const Scene scene;
  track::GreyKcf grey(scene.box_at(0));
  track::GreyKcf colour(scene.box_at(0));
  for (int k = 1; k <= 20; ++k) {
    const cv::Mat g = scene.render(k);
    cv::Mat bgr;
    cv::cvtColor(g, bgr, cv::COLOR_GRAY2BGR);
    EXPECT_EQ(grey.update(g), colour.update(bgr)) << "frame " << k;
  }
}

TEST(GreyKcf, ReportsAVanishedPatchAsLostAndStaysPut) {
  const Scene scene;
  track::GreyKcf filter(scene.box_at(0));
  std::optional<cv::Rect> last;
  for (int k = 1; k <= 20; ++k) {
    last = filter.update(scene.render(k));
    ASSERT_TRUE(last.has_value()) << "frame " << k;
  }
  EXPECT_FALSE(filter.update(scene.render(21, false)).has_value());  // background only
  // Nothing moved or learnt: the patch back where it was is found at once.
  const std::optional<cv::Rect> again = filter.update(scene.render(20));
  ASSERT_TRUE(again.has_value());
  EXPECT_LE(std::abs(again->x - last->x) + std::abs(again->y - last->y), 1);
}

}  // namespace

namespace {

TEST(GreyKcf, RefusesATinyBoxAndAFrameItCannotRead) {
  EXPECT_THROW(track::GreyKcf(cv::Rect(0, 0, 1, 5)), std::invalid_argument);
  track::GreyKcf filter(cv::Rect(10, 10, 20, 20));
  EXPECT_THROW((void)filter.update(cv::Mat(64, 64, CV_32FC1, cv::Scalar(0.5))), std::invalid_argument);
  EXPECT_TRUE(filter.update(cv::Mat(64, 64, CV_8UC1, cv::Scalar(90))).has_value());  // still usable
}

}  // namespace
