#pragma once

#include "region_detector.hpp"

#include <minder/core/detect/params.hpp>

#include <opencv2/dnn.hpp>

namespace minder::core::detail {

// OpenCV's ResNet-10 SSD face detector (TensorFlow graph), run on the region resized to
// input_size x input_size. Grey input is replicated to three channels.
class DnnDetector final : public RegionDetector {
 public:
  explicit DnnDetector(const DnnParams& params);
  [[nodiscard]] std::string_view name() const override { return "dnn"; }
  [[nodiscard]] std::vector<Detection> detect_roi(const cv::Mat& image, const cv::Rect& roi) override;

 private:
  DnnParams params_;
  cv::dnn::Net net_;
};

}  // namespace minder::core::detail
