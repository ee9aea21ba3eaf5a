#pragma once

#include "region_detector.hpp"

#include <minder/core/detect/params.hpp>

namespace minder::core::detail {

// The multimodal paper's colour detector: pyramid denoising, skin mask, median, erode + dilate,
// regions, ellipse fit with the face-ratio rule, and 0.7 colour + 0.3 geometry fusion. A frame
// without colour (grey, or 3-channel grey video) yields nothing: the UV rules would accept every pixel.
class SkinDetector final : public RegionDetector {
 public:
  explicit SkinDetector(const SkinParams& params);
  [[nodiscard]] std::string_view name() const override { return "skin"; }
  [[nodiscard]] std::vector<Detection> detect_roi(const cv::Mat& image, const cv::Rect& roi) override;

 private:
  SkinParams params_;
};

// The cleaned binary skin mask of a BGR image (steps 1-4 of the pipeline), 255 = skin.
[[nodiscard]] cv::Mat clean_skin_mask(const cv::Mat& bgr, const SkinParams& params);

}  // namespace minder::core::detail
