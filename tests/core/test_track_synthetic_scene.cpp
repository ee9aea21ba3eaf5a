#include <minder/eval/track/synthetic_scene.hpp>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <gtest/gtest.h>

namespace {

namespace track = minder::core::track;

// A "group photo": two bright textured squares side by side, close enough that the context
// pasted around the first one covers most of the second.
cv::Mat group_photo() {
  cv::Mat img(120, 200, CV_8UC3, cv::Scalar(40, 40, 40));
  cv::rectangle(img, cv::Rect(60, 40, 40, 40), cv::Scalar(230, 180, 150), cv::FILLED);
  cv::rectangle(img, cv::Rect(106, 40, 40, 40), cv::Scalar(20, 250, 20), cv::FILLED);
  return img;
}

track::SceneParams one_face() {
  track::SceneParams p;
  p.type = track::SceneType::A;
  p.seed = 2;  // photo index seed % 2 = 0: the first square
  p.face_width = 40.f;
  p.min_speed = p.max_speed = 0.f;
  return p;
}

// Pixels of the pure green of the second square in `image`.
int green_pixels(const cv::Mat& image) {
  cv::Mat mask;
  cv::inRange(image, cv::Scalar(0, 200, 0), cv::Scalar(80, 255, 80), mask);
  return cv::countNonZero(mask);
}

TEST(SyntheticScene, AnotherAnnotatedFaceOfThePhotoIsCutOutOfTheContext) {
  const cv::Mat photo = group_photo();
  const std::vector<track::FacePhoto> shared{{photo, {60, 40, 40, 40}}, {photo, {106, 40, 40, 40}}};
  const track::SyntheticScene scene(shared, one_face());
  EXPECT_EQ(scene.photo_indices(), std::vector<std::size_t>{0});
  EXPECT_EQ(green_pixels(scene.render(0).image), 0) << "the second face must not be pasted without ground truth";
}

TEST(SyntheticScene, AFaceOfAnotherPhotoIsNotCutOut) {
  // Same pixels, but the second box belongs to a different image: nothing to cut from the first.
  const std::vector<track::FacePhoto> separate{{group_photo(), {60, 40, 40, 40}}, {group_photo(), {106, 40, 40, 40}}};
  const track::SyntheticScene scene(separate, one_face());
  EXPECT_GT(green_pixels(scene.render(0).image), 100);
}

}  // namespace
