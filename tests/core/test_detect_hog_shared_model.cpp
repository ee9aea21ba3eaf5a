// dlib's HOG detector is decoded once per process and copied into every HogScanner: scanners
// built on two threads at once (as DetectorPool builds instances while a frame runs) must find
// exactly what a scanner built alone finds, and keep doing so after one of them is gone.
#include <minder/core/detect/factory.hpp>
#include <minder/core/source/drawn_face.hpp>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <memory>
#include <thread>

namespace mc = minder::core;

namespace {

cv::Mat two_faces() {
  cv::Mat img(300, 420, CV_8UC3);
  cv::RNG rng(5);
  rng.fill(img, cv::RNG::UNIFORM, 60, 110);
  cv::GaussianBlur(img, img, {0, 0}, 2.0);
  mc::draw_face(img, {110, 150}, 100);
  mc::draw_face(img, {300, 140}, 90);
  return img;
}

std::unique_ptr<mc::FaceDetector> hog() {
  mc::DetectorParams p;
  p.method = mc::DetectorMethod::hog;
  return mc::create_face_detector(p);
}

void expect_same(const std::vector<mc::Detection>& a, const std::vector<mc::Detection>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].box, b[i].box);
    EXPECT_EQ(a[i].score, b[i].score);
  }
}

}  // namespace

TEST(HogSharedModel, ScannersBuiltOnTwoThreadsAtOnceFindWhatOneFinds) {
  const cv::Mat image = two_faces();
  const auto alone = hog()->detect(image);
  ASSERT_EQ(alone.size(), 2u) << "the drawn faces are the comparison's subject";

  std::unique_ptr<mc::FaceDetector> a, b;
  std::thread first([&] { a = hog(); });
  std::thread second([&] { b = hog(); });
  first.join();
  second.join();
  std::vector<mc::Detection> from_a, from_b;
  std::thread scan_a([&] { from_a = a->detect(image); });
  std::thread scan_b([&] { from_b = b->detect(image); });
  scan_a.join();
  scan_b.join();
  expect_same(alone, from_a);
  expect_same(alone, from_b);

  a.reset();  // a copy owns its filters: the others keep working
  expect_same(alone, b->detect(image));
  expect_same(alone, hog()->detect(image));
}
