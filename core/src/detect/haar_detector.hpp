#pragma once

#include "cascade_scanner.hpp"
#include "region_detector.hpp"

namespace minder::core::detail {

// Viola-Jones (as in Fahn & Wang) over the grey, histogram-equalised image.
class HaarDetector final : public RegionDetector {
 public:
  explicit HaarDetector(const HaarParams& params);
  [[nodiscard]] std::string_view name() const override { return "haar"; }
  [[nodiscard]] std::vector<Detection> detect_roi(const cv::Mat& image, const cv::Rect& roi) override;

 private:
  HaarParams params_;
  CascadeScanner scanner_;
};

}  // namespace minder::core::detail
