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

cv::Rect2f detector_box_of(const cv::Rect2f& box, const FaceBoxParams& p) {
  const double d = detector_width_of(box, p);
  const double cx = box.x + box.width / 2.0 - p.offset_x * d;
  const double cy = box.y + box.height / 2.0 - p.offset_y * d;
  return {static_cast<float>(cx - d / 2), static_cast<float>(cy - d / 2), static_cast<float>(d),
          static_cast<float>(d)};
}

cv::Rect2f convert_box(const cv::Rect2f& box, const FaceBoxParams& from, const FaceBoxParams& to) {
  return face_box_of(detector_box_of(box, from), to);
}

double detector_width_of(const cv::Rect2f& face, const FaceBoxParams& p) {
  return p.width > 0.0 ? face.width / p.width : face.width;
}

cv::Rect2f face_region(const Track& track) {
  const Ellipse& e = track.ellipse;
  return {e.center.x - e.axes.width / 2, e.center.y - e.axes.height / 2, e.axes.width, e.axes.height};
}

}  // namespace minder::core::track
