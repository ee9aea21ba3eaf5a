// Shared base of the detectors: full-frame and region mode both reduce to "detect inside one
// rectangle of the full image", so min/max face sizes stay relative to the whole frame.
#pragma once

#include <minder/core/face_detector.hpp>

namespace minder::core::detail {

class RegionDetector : public FaceDetector {
 public:
  [[nodiscard]] std::vector<Detection> detect(const cv::Mat& image) final;
  [[nodiscard]] std::vector<Detection> detect(const cv::Mat& image,
                                              const std::vector<cv::Rect>& regions) final;
  [[nodiscard]] std::vector<Detection> detect(const cv::Mat& image,
                                              const std::vector<ScanSlice>& slices) final;
  // One slice's part of detect(image, slices): merge_slices over every slice's result, in the
  // slices' order, is detect(image, slices) (DetectorPool runs the slices on several instances).
  [[nodiscard]] std::vector<Detection> detect_slice(const cv::Mat& image, const ScanSlice& slice);
  // scan(image, slices) with candidates; scan_slice is to it what detect_slice is to detect
  // (merge_scans over the slices' results).
  [[nodiscard]] ScanResult scan(const cv::Mat& image, const std::vector<ScanSlice>& slices) final;
  [[nodiscard]] ScanResult scan_slice(const cv::Mat& image, const ScanSlice& slice);

  // Faces inside `roi` (already clipped to `image`, non-empty), boxes in image coordinates.
  [[nodiscard]] virtual std::vector<Detection> detect_roi(const cv::Mat& image,
                                                          const cv::Rect& roi) = 0;
  // The same, scanning only windows `min_size`..`max_size` wide where the method can (0 = its
  // own limit). Default: detect_roi, the bounds ignored.
  [[nodiscard]] virtual std::vector<Detection> detect_sized(const cv::Mat& image, const cv::Rect& roi,
                                                            int min_size, int max_size);
  // detect_sized and the candidates of the same scan (face_detector.hpp, ScanResult; `new_faces`
  // as in ScanSlice). Default: detect_sized (detect_roi without bounds), no candidates.
  [[nodiscard]] virtual ScanResult scan_sized(const cv::Mat& image, const cv::Rect& roi, int min_size, int max_size,
                                              bool new_faces);
};

// detect(image, slices) from detect_slice's results, one per slice in order (empty ones too).
[[nodiscard]] std::vector<Detection> merge_slices(std::vector<std::vector<Detection>> per_slice);

// scan(image, slices) from scan_slice's results: the faces merged as merge_slices merges them,
// the candidates likewise, without those that overlap a face of another slice.
[[nodiscard]] ScanResult merge_scans(std::vector<ScanResult> per_slice);

// 8UC1 view or copy of a BGR or grey image.
[[nodiscard]] cv::Mat to_grey(const cv::Mat& image);
// 8UC3 view or copy of a BGR or grey image.
[[nodiscard]] cv::Mat to_bgr(const cv::Mat& image);
// Throws std::invalid_argument unless `image` is 8UC1 or 8UC3 and non-empty.
void require_image(const cv::Mat& image);

}  // namespace minder::core::detail
