#pragma once

#include "region_detector.hpp"

#include <minder/core/detect/params.hpp>

#include <memory>

namespace minder::core::detail {

// dlib's HOG + linear SVM frontal face detector (80 x 80 window, 5 pose filters).
// Wraps dlib privately: no dlib type leaks into headers. Not thread-safe.
class HogScanner {
 public:
  // max_levels = pyramid levels scanned (each 5/6 the size of the previous; level k finds faces
  // about 80 x 1.2^k pixels wide); 0 = as many as the image allows (dlib's default).
  explicit HogScanner(int max_levels = 0);
  ~HogScanner();
  HogScanner(const HogScanner&) = delete;
  HogScanner& operator=(const HogScanner&) = delete;

  // Faces in `grey` (8UC1) after `upsample` doublings, with score = SVM margin (> min_margin),
  // boxes in `grey` coordinates.
  [[nodiscard]] std::vector<Detection> scan(const cv::Mat& grey, int upsample, double min_margin);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

class HogDetector final : public RegionDetector {
 public:
  explicit HogDetector(const HogParams& params);
  [[nodiscard]] std::string_view name() const override { return "hog"; }
  [[nodiscard]] std::vector<Detection> detect_roi(const cv::Mat& image, const cv::Rect& roi) override;

 private:
  HogParams params_;
  HogScanner scanner_;
};

// Maps an SVM margin onto (0, 1): 0.5 at the detector's own threshold of zero.
[[nodiscard]] float margin_to_score(double margin);

}  // namespace minder::core::detail
