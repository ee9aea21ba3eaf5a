#include "landmark_detectors.hpp"

#include <stdexcept>

namespace minder::core::attention {

std::unique_ptr<LandmarkDetector> create_landmark_detector(const LandmarkParams& params) {
  switch (params.method) {
    case LandmarkMethod::dlib: return make_dlib_landmarks(params);
    case LandmarkMethod::lbf: return make_lbf_landmarks(params);
  }
  throw std::invalid_argument("unknown landmark method");
}

cv::Rect2f adapt_face_box(const cv::Rect2f& box, const LandmarkParams& params) {
  const float s = static_cast<float>(params.box_scale);
  const cv::Point2f c(box.x + box.width / 2.f, box.y + box.height * (0.5f + static_cast<float>(params.box_shift)));
  return {c.x - box.width * s / 2.f, c.y - box.height * s / 2.f, box.width * s, box.height * s};
}

}  // namespace minder::core::attention
