#include "haar_detector.hpp"

#include <opencv2/imgproc.hpp>

#include <stdexcept>

namespace minder::core::detail {

HaarDetector::HaarDetector(const HaarParams& params) : params_(params), scanner_(params.cascade) {
  if (params.scale_factor <= 1.0) throw std::invalid_argument("haar.scale_factor must be > 1");
  if (params.min_neighbors < 0) throw std::invalid_argument("haar.min_neighbors must be >= 0");
  if (params.min_size < 1) throw std::invalid_argument("haar.min_size must be >= 1");
}

std::vector<Detection> HaarDetector::detect_roi(const cv::Mat& image, const cv::Rect& roi) {
  cv::Mat grey;
  cv::equalizeHist(to_grey(image(roi)), grey);
  const auto [lo, hi] = face_size_limits(image.size(), params_.min_size, params_.min_size_fraction,
                                         params_.max_size_fraction);
  ScanParams scan{params_.grouping, params_.scale_factor, params_.min_neighbors,
                  params_.cluster_distance, lo, hi};
  auto faces = scanner_.scan(grey, scan);
  for (auto& f : faces) f.box += cv::Point2f(roi.tl());
  return faces;
}

}  // namespace minder::core::detail
