#include "skin_detector.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace minder::core::detail {

SkinDetector::SkinDetector(const SkinParams& params) : params_(params) {
  if (params.median_kernel < 1 || params.median_kernel % 2 == 0)
    throw std::invalid_argument("skin.median_kernel must be odd and >= 1");
  if (params.min_ratio < 1.0 || params.max_ratio < params.min_ratio)
    throw std::invalid_argument("skin: need 1 <= min_ratio <= max_ratio");
  if (params.pyramid_levels < 0 || params.morph_iterations < 0)
    throw std::invalid_argument("skin: pyramid_levels and morph_iterations must be >= 0");
}

cv::Mat clean_skin_mask(const cv::Mat& bgr, const SkinParams& p) {
  // Down and back up the Gaussian pyramid: removes sensor noise that would otherwise speckle
  // the per-pixel classification.
  cv::Mat smooth = bgr;
  for (int i = 0; i < p.pyramid_levels && smooth.cols >= 4 && smooth.rows >= 4; ++i) {
    cv::Mat down, up;
    cv::pyrDown(smooth, down);
    cv::pyrUp(down, up, smooth.size());
    smooth = up;
  }
  cv::Mat mask = skin_mask(smooth, p.rule);
  if (p.median_kernel > 1) cv::medianBlur(mask, mask, p.median_kernel);
  if (p.morph_iterations > 0) {
    const cv::Mat k = cv::getStructuringElement(cv::MORPH_RECT, {3, 3});
    cv::erode(mask, mask, k, {-1, -1}, p.morph_iterations);
    cv::dilate(mask, mask, k, {-1, -1}, p.morph_iterations);
  }
  return mask;
}

std::vector<Detection> SkinDetector::detect_roi(const cv::Mat& image, const cv::Rect& roi) {
  if (!has_colour(image(roi))) return {};
  const cv::Mat mask = clean_skin_mask(image(roi), params_);
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  const double min_area = params_.min_area_fraction * static_cast<double>(image.total());
  const double mid = 0.5 * (params_.min_ratio + params_.max_ratio);
  const double half = std::max(1e-6, 0.5 * (params_.max_ratio - params_.min_ratio));
  std::vector<Detection> out;
  for (const auto& contour : contours) {
    const double area = cv::contourArea(contour);
    if (area < min_area || contour.size() < 5) continue;
    const cv::RotatedRect e = cv::fitEllipse(contour);
    const double major = std::max(e.size.width, e.size.height);
    const double minor = std::min(e.size.width, e.size.height);
    if (minor <= 0) continue;
    const double ratio = major / minor;
    if (ratio < params_.min_ratio || ratio > params_.max_ratio) continue;  // face-ratio rule
    // Colour score: how much of the fitted ellipse the skin region fills. Geometry score:
    // 1 at the middle of the face-ratio range, 0.5 at its ends.
    const double ellipse_area = CV_PI * major * minor / 4.0;
    const double colour = std::min(1.0, area / ellipse_area);
    const double geometry = 1.0 - 0.5 * std::abs(ratio - mid) / half;
    const double score = params_.colour_weight * colour + params_.geometry_weight * geometry;
    if (score < params_.min_score) continue;
    const cv::Rect2f box = cv::Rect2f(e.boundingRect2f()) & cv::Rect2f(0, 0, roi.width, roi.height);
    out.push_back({box + cv::Point2f(roi.tl()), static_cast<float>(score)});
  }
  return out;
}

}  // namespace minder::core::detail
