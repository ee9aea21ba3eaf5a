#include <minder/core/face_detector.hpp>

namespace minder::core {

std::vector<Detection> FaceDetector::detect(const cv::Mat& image, const std::vector<ScanSlice>& slices) {
  const cv::Rect full(0, 0, image.cols, image.rows);
  if (slices.size() == 1 && (slices.front().roi & full) == full) return detect(image);
  std::vector<cv::Rect> regions;
  regions.reserve(slices.size());
  for (const ScanSlice& s : slices) regions.push_back(s.roi);
  return detect(image, regions);
}

ScanResult FaceDetector::scan(const cv::Mat& image, const std::vector<ScanSlice>& slices) {
  return {detect(image, slices), {}};
}

std::vector<ScanSlice> FaceDetector::plan_sweep(cv::Size size, int /*pieces*/) const {
  return {ScanSlice{cv::Rect(0, 0, size.width, size.height)}};
}

}  // namespace minder::core
