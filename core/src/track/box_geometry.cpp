#include <minder/core/track/box_geometry.hpp>

#include <cmath>

namespace minder::core::track {

cv::Point2f centre(const cv::Rect2f& r) { return {r.x + r.width / 2, r.y + r.height / 2}; }

double centre_distance(const cv::Rect2f& a, const cv::Rect2f& b) {
  const cv::Point2f d = centre(a) - centre(b);
  return std::hypot(d.x, d.y);
}

}  // namespace minder::core::track
