#include <minder/core/recognize/features.hpp>

#include <array>
#include <bit>
#include <cmath>

namespace minder::core::recognize {

namespace {

// Uniform LBP(8,1): the 58 codes with at most two 0/1 transitions get their own bin, all
// others share bin 58.
std::array<std::uint8_t, 256> uniform_bins() {
  std::array<std::uint8_t, 256> bins{};
  std::uint8_t next = 0;
  for (int code = 0; code < 256; ++code) {
    const auto rotated = static_cast<unsigned>(((code << 1) | (code >> 7)) & 0xff);
    bins[static_cast<std::size_t>(code)] =
        std::popcount(static_cast<unsigned>(code) ^ rotated) <= 2 ? next++ : 58;
  }
  return bins;
}

}  // namespace

std::size_t lbp_feature_size(cv::Size face, const LbpFeatureParams& p) {
  const int cx = (face.width - 2 - p.cell) / p.stride + 1, cy = (face.height - 2 - p.cell) / p.stride + 1;
  return cx > 0 && cy > 0 ? static_cast<std::size_t>(cx * cy) * kLbpBins : 0;
}

void lbp_features(const cv::Mat& face, const LbpFeatureParams& p, float* out) {
  static const std::array<std::uint8_t, 256> kBins = uniform_bins();
  const int w = face.cols - 2, h = face.rows - 2;
  cv::Mat codes(h, w, CV_8U);
  for (int y = 0; y < h; ++y) {
    const std::uint8_t* r0 = face.ptr<std::uint8_t>(y);
    const std::uint8_t* r1 = face.ptr<std::uint8_t>(y + 1);
    const std::uint8_t* r2 = face.ptr<std::uint8_t>(y + 2);
    std::uint8_t* o = codes.ptr<std::uint8_t>(y);
    for (int x = 0; x < w; ++x) {
      const std::uint8_t c = r1[x + 1];
      const unsigned code = (r0[x] >= c) << 7 | (r0[x + 1] >= c) << 6 | (r0[x + 2] >= c) << 5 |
                            (r1[x + 2] >= c) << 4 | (r2[x + 2] >= c) << 3 | (r2[x + 1] >= c) << 2 |
                            (r2[x] >= c) << 1 | (r1[x] >= c);
      o[x] = kBins[code];
    }
  }
  // Square-rooted normalised histograms (Hellinger embedding): Euclidean distance between
  // them behaves like the chi-square distance LBPH uses, which is what the linear DCV needs.
  const float norm = 1.0f / static_cast<float>(p.cell * p.cell);
  for (int y0 = 0; y0 + p.cell <= h; y0 += p.stride)
    for (int x0 = 0; x0 + p.cell <= w; x0 += p.stride) {
      std::array<int, kLbpBins> hist{};
      for (int y = y0; y < y0 + p.cell; ++y) {
        const std::uint8_t* row = codes.ptr<std::uint8_t>(y);
        for (int x = x0; x < x0 + p.cell; ++x) ++hist[row[x]];
      }
      for (std::size_t b = 0; b < kLbpBins; ++b) *out++ = std::sqrt(static_cast<float>(hist[b]) * norm);
    }
}

}  // namespace minder::core::recognize
