// A face descriptor that needs no trained model: a vector describing one normalised crop, and
// the distance between two of them. Grouping faces nobody enrolled (stranger_groups.hpp) needs
// it, since the recogniser's own distances only measure a face against the enrolled classes.
//
// The descriptor is the uniform-LBP feature vector DCV can run on (features.hpp), centred and
// scaled to unit length so the overall brightness and contrast of the crop drop out; the
// distance is Euclidean, in [0, 2].
//
// Thread-safety: a FaceDescriber is immutable; describe() may be called concurrently.
#pragma once

#include <minder/core/recognize/features.hpp>

#include <opencv2/core.hpp>

#include <memory>
#include <vector>

namespace minder::core::recognize {

using Descriptor = std::vector<float>;

class FaceDescriber {
 public:
  virtual ~FaceDescriber() = default;
  // `face` is a normalised 8UC1 crop (normalize_face). Throws std::invalid_argument when the
  // crop is empty, not 8UC1 or too small for the descriptor.
  [[nodiscard]] virtual Descriptor describe(const cv::Mat& face) const = 0;
};

[[nodiscard]] std::unique_ptr<const FaceDescriber> make_lbp_describer(LbpFeatureParams params = {});

// Euclidean distance; the two must have the same length (std::invalid_argument otherwise).
[[nodiscard]] double descriptor_distance(const Descriptor& a, const Descriptor& b);

}  // namespace minder::core::recognize
