// Skin-colour pixel rules of the multimodal paper (Fig. 5, equations (1)-(11)) and the colour
// conversions they are written in. Pure functions: thread-safe, no state.
//
// Conversions from 8-bit BGR (Y in [0, 255]; chroma as real numbers, never clipped):
//  - YUV (analogue BT.601, the space of the paper's UV rules): Y = 0.299 R + 0.587 G + 0.114 B,
//    U = 0.492 (B - Y), V = 0.877 (R - Y), signed and centred on zero. This equals OpenCV's
//    COLOR_BGR2YUV minus 128 before rounding and saturation. Grey pixels have U = V = 0.
//  - YCrCb (digital BT.601 as in OpenCV's COLOR_BGR2YCrCb, the space of rule (1)-(2)):
//    Cr = 0.713 (R - Y) + 128, Cb = 0.564 (B - Y) + 128. Grey pixels have Cr = Cb = 128.
// On real skin (the dlib_faces colour photos, see `minder-eval skin`) the skin clusters sit
// inside the UV rules with this scaling: U around -15, V around +20.
//
// Note that the UV rules accept grey (U = V = 0): on a grey frame every pixel passes them,
// so callers must check that an image carries colour before trusting a UV skin mask.
#pragma once

#include <opencv2/core.hpp>

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

namespace minder::core {

struct Yuv {
  double y = 0.0;
  double u = 0.0;  // signed, 0 = grey
  double v = 0.0;  // signed, 0 = grey
};

struct YCrCb {
  double y = 0.0;
  double cr = 128.0;  // offset by 128, as OpenCV stores it
  double cb = 128.0;
};

[[nodiscard]] Yuv bgr_to_yuv(std::uint8_t b, std::uint8_t g, std::uint8_t r);
[[nodiscard]] YCrCb bgr_to_ycrcb(std::uint8_t b, std::uint8_t g, std::uint8_t r);

// (1)-(2): 138 < Cr < 178 and 200 < Cb + 0.6 Cr < 215.
[[nodiscard]] bool skin_ycrcb(double cr, double cb);
// (3)-(4): -30 < U < 5 and -4.2 < V < 28.8.
[[nodiscard]] bool skin_uv_simple(double u, double v);
// (5)-(8): V < 30, U > 0.45 V - 37.65, U > -2.37 V - 17.65, U < 0.206 V + 2.94.
[[nodiscard]] bool skin_uv_linear(double u, double v);
// (9)-(11), the paper's best: V < 30, U < 0.206 V + 2.94, U > 0.08 V^2 - 2.4 V - 17.2.
[[nodiscard]] bool skin_uv_nonlinear(double u, double v);

enum class SkinRule { ycrcb, uv_simple, uv_linear, uv_nonlinear };

inline constexpr std::array<SkinRule, 4> kSkinRules{SkinRule::ycrcb, SkinRule::uv_simple,
                                                    SkinRule::uv_linear, SkinRule::uv_nonlinear};

// "ycrcb", "uv_simple", "uv_linear", "uv_nonlinear".
[[nodiscard]] std::string_view to_string(SkinRule rule);
[[nodiscard]] std::optional<SkinRule> skin_rule_from_string(std::string_view name);

// One 8-bit BGR pixel under `rule` (converts, then applies the rule).
[[nodiscard]] bool is_skin(SkinRule rule, std::uint8_t b, std::uint8_t g, std::uint8_t r);

// Binary mask (CV_8UC1, 255 = skin, 0 = not) of a BGR 8UC3 image, pixel by pixel with is_skin.
// A grey 8UC1 image carries no chroma: its mask is all zero. Throws std::invalid_argument for
// any other type.
[[nodiscard]] cv::Mat skin_mask(const cv::Mat& image, SkinRule rule);

// Whether a BGR image carries usable colour: the share of pixels whose chroma magnitude
// max(|B-G|, |G-R|, |R-B|) exceeds `min_chroma` is at least `min_share`. A grey 8UC1 image,
// or a 3-channel copy of grey video, has none.
[[nodiscard]] bool has_colour(const cv::Mat& image, int min_chroma = 12, double min_share = 0.05);

}  // namespace minder::core
