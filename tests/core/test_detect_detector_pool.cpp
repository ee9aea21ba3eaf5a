// DetectorPool: the slices of one detection spread over several detector instances on OpenCV's
// pool give exactly what one instance gives for the same slices (boxes, scores, order, the
// merge of faces seen through two overlapping windows), and more instances are built only when
// more than one thread can use them. Faces are core/source/drawn_face.hpp's.
#include <minder/core/detect/detector_pool.hpp>
#include <minder/core/detect/factory.hpp>
#include <minder/core/source/drawn_face.hpp>

#include "support/opencv_threads.hpp"

#include <gtest/gtest.h>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>

namespace mc = minder::core;

namespace {

using Threads = minder::test::OpenCvThreads;

constexpr int kFace = 70;
const std::vector<cv::Point> kCentres{{90, 110}, {250, 110}, {420, 120}, {560, 110}, {160, 330}, {470, 340}};

cv::Mat frame() {
  cv::Mat img(480, 640, CV_8UC3);
  cv::RNG rng(11);
  rng.fill(img, cv::RNG::UNIFORM, 60, 110);
  cv::GaussianBlur(img, img, {0, 0}, 3.0);
  for (const cv::Point& c : kCentres) mc::draw_face(img, c, kFace);
  return img;
}

// A search window 2.2 faces wide around every face, the first two overlapping a shared face,
// one with size bounds, and one wholly outside the frame.
std::vector<mc::ScanSlice> windows() {
  std::vector<mc::ScanSlice> out;
  for (const cv::Point& c : kCentres) {
    const int half = kFace * 11 / 10;
    out.push_back({cv::Rect(c.x - half, c.y - half, 2 * half, 2 * half)});
  }
  out.push_back({cv::Rect(170, 40, 160, 150)});  // overlaps the second face's window
  out[2].min_size = kFace / 2;
  out[2].max_size = kFace * 2;
  out.push_back({cv::Rect(700, 500, 50, 50)});
  return out;
}

mc::DetectorPool::Factory fused_factory() {
  return [] { return mc::create_face_detector(mc::DetectorParams{}); };
}

void expect_same(const std::vector<mc::Detection>& a, const std::vector<mc::Detection>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].box, b[i].box) << i;
    EXPECT_EQ(a[i].score, b[i].score) << i;
  }
}

}  // namespace

TEST(DetectorPool, SlicesOnTwoThreadsGiveWhatOneInstanceGives) {
  const cv::Mat image = frame();
  const auto one = mc::create_face_detector(mc::DetectorParams{})->detect(image, windows());
  ASSERT_GE(one.size(), kCentres.size() - 1);  // the comparison below is over real faces

  const Threads two(2);
  mc::DetectorPool pool(fused_factory()(), fused_factory());
  for (int repeat = 0; repeat < 3; ++repeat) expect_same(pool.detect(image, windows()), one);
  EXPECT_EQ(pool.size(), 2u);  // the second instance ran slices
}

TEST(DetectorPool, OneThreadOrOneSliceStaysOnTheFirstInstance) {
  const cv::Mat image = frame();
  mc::DetectorPool pool(fused_factory()(), fused_factory());
  {
    const Threads one(1);
    EXPECT_FALSE(pool.detect(image, windows()).empty());
  }
  const Threads two(2);
  EXPECT_FALSE(pool.detect(image, {windows().front()}).empty());
  EXPECT_EQ(pool.size(), 1u);
}

TEST(DetectorPool, WithoutAFactoryEverySliceRunsOnTheGivenDetector) {
  const cv::Mat image = frame();
  const auto one = mc::create_face_detector(mc::DetectorParams{})->detect(image, windows());
  const Threads two(2);
  mc::DetectorPool pool(fused_factory()());
  expect_same(pool.detect(image, windows()), one);
  EXPECT_EQ(pool.size(), 1u);
}

TEST(DetectorPool, RejectsNoDetectorAndABadImage) {
  EXPECT_THROW(mc::DetectorPool(nullptr), std::invalid_argument);
  const Threads two(2);
  mc::DetectorPool pool(fused_factory()(), fused_factory());
  EXPECT_THROW((void)pool.detect(cv::Mat(), windows()), std::invalid_argument);
  EXPECT_THROW((void)pool.detect(cv::Mat(480, 640, CV_32F, cv::Scalar(0)), windows()), std::invalid_argument);
}
