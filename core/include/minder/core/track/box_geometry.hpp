// Box centres and the distance between them, as the tracker's association and birth rules use
// them. Pure; thread-safe.
#pragma once

#include <opencv2/core/types.hpp>

namespace minder::core::track {

[[nodiscard]] cv::Point2f centre(const cv::Rect2f& r);
// Distance between the two boxes' centres, in pixels.
[[nodiscard]] double centre_distance(const cv::Rect2f& a, const cv::Rect2f& b);

}  // namespace minder::core::track
