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
  std::vector<ScanSlice> slices;
  slices.reserve(regions.size());
  for (const cv::Rect& r : regions) slices.push_back({r});
  return detect(image, slices);
}

std::vector<Detection> RegionDetector::detect(const cv::Mat& image, const std::vector<ScanSlice>& slices) {
  require_image(image);
  std::vector<std::vector<Detection>> found;
  found.reserve(slices.size());
  for (const ScanSlice& s : slices) found.push_back(detect_slice(image, s));
  return merge_slices(std::move(found));
}

std::vector<Detection> RegionDetector::detect_slice(const cv::Mat& image, const ScanSlice& slice) {
  require_image(image);
  const cv::Rect roi = slice.roi & cv::Rect(0, 0, image.cols, image.rows);
  if (roi.area() == 0) return {};
  return slice.min_size > 0 || slice.max_size > 0 ? detect_sized(image, roi, slice.min_size, slice.max_size)
                                                  : detect_roi(image, roi);
}

std::vector<Detection> merge_slices(std::vector<std::vector<Detection>> per_slice) {
  std::vector<Detection> all;
  for (auto& found : per_slice) all.insert(all.end(), found.begin(), found.end());
  return per_slice.size() > 1 ? suppress_overlaps(std::move(all), kDuplicateIou) : all;
}

std::vector<Detection> RegionDetector::detect_sized(const cv::Mat& image, const cv::Rect& roi, int /*min_size*/,
                                                    int /*max_size*/) {
  return detect_roi(image, roi);
}

}  // namespace minder::core::detail
