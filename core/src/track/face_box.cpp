#include <minder/core/track/face_box.hpp>

namespace minder::core::track {

cv::Rect2f face_box_of(const cv::Rect2f& detection, const FaceBoxParams& p) {
  const double d = detection.width;
  const double cx = detection.x + detection.width / 2.0 + p.offset_x * d;
  const double cy = detection.y + detection.height / 2.0 + p.offset_y * d;
  const double w = p.width * d;
  const double h = p.height * d;
  return {static_cast<float>(cx - w / 2), static_cast<float>(cy - h / 2), static_cast<float>(w),
          static_cast<float>(h)};
}

double detector_width_of(const cv::Rect2f& face, const FaceBoxParams& p) {
  return p.width > 0.0 ? face.width / p.width : face.width;
}

}  // namespace minder::core::track
