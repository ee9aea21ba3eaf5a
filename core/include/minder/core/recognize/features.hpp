// Feature vectors DCV can run on instead of raw pixels. Pure functions: thread-safe.
#pragma once

#include <opencv2/core.hpp>

#include <cstddef>

namespace minder::core::recognize {

inline constexpr std::size_t kLbpBins = 59;

// Uniform LBP(8,1) histograms over square cells sliding by `stride`, square-rooted.
struct LbpFeatureParams {
  int cell = 12;   // cell side, pixels
  int stride = 8;  // step between cells (cells overlap when stride < cell)

  bool operator==(const LbpFeatureParams&) const = default;
};

// Length of the vector lbp_features writes for a crop of `face` size (0 if too small).
[[nodiscard]] std::size_t lbp_feature_size(cv::Size face, const LbpFeatureParams& p);

// Writes lbp_feature_size() floats to `out`; `face` is 8UC1.
void lbp_features(const cv::Mat& face, const LbpFeatureParams& p, float* out);

}  // namespace minder::core::recognize
