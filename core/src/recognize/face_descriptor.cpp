#include <minder/core/recognize/face_descriptor.hpp>

#include <cmath>
#include <numeric>
#include <stdexcept>

namespace minder::core::recognize {

namespace {

class LbpDescriber final : public FaceDescriber {
 public:
  explicit LbpDescriber(LbpFeatureParams p) : params_(p) {}

  Descriptor describe(const cv::Mat& face) const override {
    if (face.empty() || face.type() != CV_8UC1) throw std::invalid_argument("face descriptor: crop must be 8UC1");
    // LBP codes need a one-pixel border, and a cell must fit inside what is left.
    if (face.cols - 2 < params_.cell || face.rows - 2 < params_.cell)
      throw std::invalid_argument("face descriptor: crop smaller than one LBP cell");
    const std::size_t n = lbp_feature_size(face.size(), params_);
    Descriptor d(n);
    lbp_features(face.isContinuous() ? face : face.clone(), params_, d.data());
    const double mean = std::accumulate(d.begin(), d.end(), 0.0) / static_cast<double>(n);
    double norm = 0;
    for (float& x : d) {
      x = static_cast<float>(x - mean);
      norm += static_cast<double>(x) * x;
    }
    // A flat crop has no texture at all: every histogram is the same and the centred vector is
    // zero; it stays zero (distance 1 to any unit descriptor) rather than dividing by nothing.
    if (norm > 0)
      for (float& x : d) x = static_cast<float>(x / std::sqrt(norm));
    return d;
  }

 private:
  LbpFeatureParams params_;
};

}  // namespace

std::unique_ptr<const FaceDescriber> make_lbp_describer(LbpFeatureParams params) {
  if (params.cell < 1 || params.stride < 1) throw std::invalid_argument("face descriptor: cell and stride must be >= 1");
  return std::make_unique<LbpDescriber>(params);
}

double descriptor_distance(const Descriptor& a, const Descriptor& b) {
  if (a.size() != b.size()) throw std::invalid_argument("face descriptors of different lengths");
  double s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double d = static_cast<double>(a[i]) - b[i];
    s += d * d;
  }
  return std::sqrt(s);
}

}  // namespace minder::core::recognize
