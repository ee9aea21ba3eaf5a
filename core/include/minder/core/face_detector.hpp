// The face detector seam: every method (Viola–Jones, skin colour, DNN, HOG, fused) implements
// this interface, and the factory in <minder/core/detect/factory.hpp> builds one from its Params.
// An instance is not thread-safe: use one per thread (the perception strand owns its own).
#pragma once

#include <minder/core/types.hpp>

#include <string_view>
#include <vector>

namespace minder::core {

class FaceDetector {
 public:
  virtual ~FaceDetector() = default;
  [[nodiscard]] virtual std::string_view name() const = 0;
  // Faces anywhere in `image` (BGR or grey).
  [[nodiscard]] virtual std::vector<Detection> detect(const cv::Mat& image) = 0;
  // Faces inside `regions` only (the tracker's search windows), boxes in full-image coordinates,
  // a face seen through two overlapping regions reported once. Regions are clipped to the image.
  [[nodiscard]] virtual std::vector<Detection> detect(const cv::Mat& image,
                                                      const std::vector<cv::Rect>& regions) = 0;
};

}  // namespace minder::core
