#include "region_detector.hpp"

#include <minder/core/detect/grouping.hpp>

#include <opencv2/imgproc.hpp>

#include <stdexcept>

namespace minder::core::detail {

namespace {
// Two regions that both contain a face report it twice, nearly the same box: far above this.
constexpr float kDuplicateIou = 0.5f;
}  // namespace

void require_image(const cv::Mat& image) {
  if (image.empty() || (image.type() != CV_8UC1 && image.type() != CV_8UC3))
    throw std::invalid_argument("face detector: expected a non-empty BGR 8UC3 or grey 8UC1 image");
}

cv::Mat to_grey(const cv::Mat& image) {
  if (image.type() == CV_8UC1) return image;
  cv::Mat grey;
  cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  return grey;
}

cv::Mat to_bgr(const cv::Mat& image) {
  if (image.type() == CV_8UC3) return image;
  cv::Mat bgr;
  cv::cvtColor(image, bgr, cv::COLOR_GRAY2BGR);
  return bgr;
}

std::vector<Detection> RegionDetector::detect(const cv::Mat& image) {
  require_image(image);
  return detect_roi(image, cv::Rect(0, 0, image.cols, image.rows));
}

std::vector<Detection> RegionDetector::detect(const cv::Mat& image,
                                              const std::vector<cv::Rect>& regions) {
  require_image(image);
  const cv::Rect full(0, 0, image.cols, image.rows);
  std::vector<Detection> all;
  for (const cv::Rect& r : regions) {
    const cv::Rect roi = r & full;
    if (roi.area() == 0) continue;
    auto found = detect_roi(image, roi);
    all.insert(all.end(), found.begin(), found.end());
  }
  return regions.size() > 1 ? suppress_overlaps(std::move(all), kDuplicateIou) : all;
}

}  // namespace minder::core::detail
