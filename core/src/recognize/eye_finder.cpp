#include <minder/core/recognize/eye_finder.hpp>

#include <opencv2/imgproc.hpp>

#include <cmath>

namespace minder::core::recognize {

std::optional<EyeCentres> find_eyes(const cv::Mat& image, const cv::Rect2f& box, attention::LandmarkDetector& landmarks) {
  if (image.empty() || box.width <= 0 || box.height <= 0) return std::nullopt;
  cv::Mat grey = image;
  if (image.channels() == 3) cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  const auto points = landmarks.fit(grey, box);
  if (!points) return std::nullopt;
  const EyeCentres eyes{attention::eye_centre(*points, attention::kLeftEyeFirst),
                        attention::eye_centre(*points, attention::kRightEyeFirst)};
  // A fit that drifted off the face (a poor box, a profile) would warp the crop worse than no
  // alignment at all, so only plausible eyes are used.
  const cv::Point2f d = eyes.right - eyes.left;
  const bool inside = box.contains(eyes.left) && box.contains(eyes.right);
  const bool apart = std::hypot(d.x, d.y) >= 0.2 * box.width;
  const bool level = d.x > 0 && std::abs(d.y) <= d.x;
  if (!inside || !apart || !level) return std::nullopt;
  return eyes;
}

EyeCentres eyes_in_box(const EyeCentres& eyes, const cv::Rect2f& box) {
  const auto frac = [&](cv::Point2f p) { return cv::Point2f((p.x - box.x) / box.width, (p.y - box.y) / box.height); };
  return {frac(eyes.left), frac(eyes.right)};
}

EyeCentres eyes_from_box(const EyeCentres& fractions, const cv::Rect2f& box) {
  const auto pix = [&](cv::Point2f f) { return cv::Point2f(box.x + f.x * box.width, box.y + f.y * box.height); };
  return {pix(fractions.left), pix(fractions.right)};
}

}  // namespace minder::core::recognize
