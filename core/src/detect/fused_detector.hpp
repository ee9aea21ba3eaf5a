#pragma once

#include "cascade_scanner.hpp"
#include "hog_detector.hpp"
#include "region_detector.hpp"

#include <optional>

namespace minder::core::detail {

// The default detector: propose with a cascade, then confirm each proposal.
//  0. Colour frames: the cascade searches only windows around skin (UV nonlinear rule, clearly
//     red, at half resolution); overlapping windows merge. Grey frames are searched whole.
//  1. The frontal Haar cascade with a small minimum size proposes candidates (high recall:
//     alone it finds 42/43 dlib_faces faces but also 5 false ones).
//  2. On colour frames a proposal whose centre holds too little skin (paper 2's UV nonlinear
//     rule) is refused outright, before the costlier check. Grey frames skip this step (colour
//     says nothing there) and rely on step 3 alone.
//  3. The survivor's neighbourhood is cropped, scaled so the face is `verify_size` wide, and
//     dlib's HOG detector must find a face overlapping it there. Scanning a small crop at a
//     known scale costs a fraction of a full HOG scan (which would need 2x upsampling to see
//     40 px faces), and the two detectors' errors are largely independent (Haar-like texture
//     vs gradient orientation).
// Box = the verifier's (tight, like the ground truth), score = verifier's margin mapped to (0,1).
class FusedDetector final : public RegionDetector {
 public:
  explicit FusedDetector(const FusedParams& params);
  [[nodiscard]] std::string_view name() const override { return "fused"; }
  [[nodiscard]] std::vector<Detection> detect_roi(const cv::Mat& image, const cv::Rect& roi) override;

 private:
  [[nodiscard]] std::vector<cv::Rect> skin_windows(const cv::Mat& bgr, int min_face) const;
  [[nodiscard]] double skin_share(const cv::Mat& bgr, const cv::Rect2f& box) const;
  [[nodiscard]] std::optional<Detection> verify(const cv::Mat& grey, const cv::Rect2f& box);

  FusedParams params_;
  CascadeScanner proposer_;
  HogScanner verifier_;
};

}  // namespace minder::core::detail
