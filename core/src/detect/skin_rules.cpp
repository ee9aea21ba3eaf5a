#include <minder/core/detect/skin_rules.hpp>

#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace minder::core {

namespace {

double luma(std::uint8_t b, std::uint8_t g, std::uint8_t r) {
  return 0.299 * r + 0.587 * g + 0.114 * b;
}

}  // namespace

Yuv bgr_to_yuv(std::uint8_t b, std::uint8_t g, std::uint8_t r) {
  const double y = luma(b, g, r);
  return {y, 0.492 * (b - y), 0.877 * (r - y)};
}

YCrCb bgr_to_ycrcb(std::uint8_t b, std::uint8_t g, std::uint8_t r) {
  const double y = luma(b, g, r);
  return {y, 0.713 * (r - y) + 128.0, 0.564 * (b - y) + 128.0};
}

bool skin_ycrcb(double cr, double cb) {
  const double plane = cb + 0.6 * cr;
  return cr > 138.0 && cr < 178.0 && plane > 200.0 && plane < 215.0;
}

bool skin_uv_simple(double u, double v) { return u > -30.0 && u < 5.0 && v > -4.2 && v < 28.8; }

bool skin_uv_linear(double u, double v) {
  return v < 30.0 && u > 0.45 * v - 37.65 && u > -2.37 * v - 17.65 && u < 0.206 * v + 2.94;
}

bool skin_uv_nonlinear(double u, double v) {
  return v < 30.0 && u < 0.206 * v + 2.94 && u > 0.08 * v * v - 2.4 * v - 17.2;
}

std::string_view to_string(SkinRule rule) {
  switch (rule) {
    case SkinRule::ycrcb: return "ycrcb";
    case SkinRule::uv_simple: return "uv_simple";
    case SkinRule::uv_linear: return "uv_linear";
    case SkinRule::uv_nonlinear: return "uv_nonlinear";
  }
  return "unknown";
}

std::optional<SkinRule> skin_rule_from_string(std::string_view name) {
  for (SkinRule rule : kSkinRules)
    if (to_string(rule) == name) return rule;
  return std::nullopt;
}

bool is_skin(SkinRule rule, std::uint8_t b, std::uint8_t g, std::uint8_t r) {
  if (rule == SkinRule::ycrcb) {
    const YCrCb c = bgr_to_ycrcb(b, g, r);
    return skin_ycrcb(c.cr, c.cb);
  }
  const Yuv c = bgr_to_yuv(b, g, r);
  switch (rule) {
    case SkinRule::uv_simple: return skin_uv_simple(c.u, c.v);
    case SkinRule::uv_linear: return skin_uv_linear(c.u, c.v);
    default: return skin_uv_nonlinear(c.u, c.v);
  }
}

cv::Mat skin_mask(const cv::Mat& image, SkinRule rule) {
  if (image.type() == CV_8UC1) return cv::Mat::zeros(image.size(), CV_8UC1);
  if (image.type() != CV_8UC3)
    throw std::invalid_argument("skin_mask: expected BGR 8UC3 or grey 8UC1, got type " +
                                std::to_string(image.type()));
  cv::Mat mask(image.size(), CV_8UC1);
  for (int y = 0; y < image.rows; ++y) {
    const auto* px = image.ptr<cv::Vec3b>(y);
    auto* out = mask.ptr<std::uint8_t>(y);
    for (int x = 0; x < image.cols; ++x)
      out[x] = is_skin(rule, px[x][0], px[x][1], px[x][2]) ? 255 : 0;
  }
  return mask;
}

bool has_colour(const cv::Mat& image, int min_chroma, double min_share) {
  if (image.type() != CV_8UC3 || image.empty()) return false;
  // Subsampled: the answer concerns the whole frame, and every 4th pixel in each direction
  // is plenty to tell colour from a 3-channel copy of grey video.
  long coloured = 0, seen = 0;
  for (int y = 0; y < image.rows; y += 4) {
    const auto* px = image.ptr<cv::Vec3b>(y);
    for (int x = 0; x < image.cols; x += 4, ++seen) {
      const int b = px[x][0], g = px[x][1], r = px[x][2];
      const int chroma = std::max({std::abs(b - g), std::abs(g - r), std::abs(r - b)});
      if (chroma > min_chroma) ++coloured;
    }
  }
  return static_cast<double>(coloured) >= min_share * static_cast<double>(seen);
}

}  // namespace minder::core
