// Face normalisation (Fahn & Wang, section 4): crop, optional eye alignment, resize to a fixed
// size, lighting normalisation. Every recogniser is trained and queried on these crops, so a
// model is only valid with the NormalizeParams it was trained with (it stores them).
// Pure functions: thread-safe.
#pragma once

#include <opencv2/core.hpp>

#include <optional>
#include <string_view>

namespace minder::core::recognize {

enum class Lighting {
  none,        // grey levels as they are
  equalize,    // global histogram equalisation
  clahe,       // contrast-limited adaptive histogram equalisation
  tan_triggs,  // gamma, difference of Gaussians, contrast equalisation (Tan & Triggs 2010)
};

[[nodiscard]] std::optional<Lighting> parse_lighting(std::string_view s);
[[nodiscard]] std::string_view to_string(Lighting l);

// Eye centres in image pixels; "left" is the eye on the left of the image.
struct EyeCentres {
  cv::Point2f left;
  cv::Point2f right;
};

struct NormalizeParams {
  cv::Size size{46, 56};          // output width x height
  Lighting lighting = Lighting::none;
  double clahe_clip = 2.0;        // CLAHE clip limit
  int clahe_tiles = 4;            // CLAHE grid is tiles x tiles
  // Eye alignment: whether crops are made from the eyes when landmarks are available (callers
  // look for eyes only when this is set; a model records it, so probes are made like its
  // training crops), and the fractions of the output size the eyes land on.
  bool align_eyes = false;
  double eye_row = 0.36;          // fraction of the height
  double eye_distance = 0.46;     // distance between the eyes, fraction of the width

  bool operator==(const NormalizeParams&) const = default;
};

// Grey 8UC1 crop of params.size. `box` is the face in `image` (BGR or grey), clipped to the
// image. With `eyes`, the crop is rotated and scaled so the eyes sit level at the configured
// places and `box` is ignored. Throws std::invalid_argument for an empty image or a box that
// misses the image.
[[nodiscard]] cv::Mat normalize_face(const cv::Mat& image, const cv::Rect2f& box,
                                     const std::optional<EyeCentres>& eyes,
                                     const NormalizeParams& params = {});

// The lighting step alone, on a grey 8UC1 image of any size; returns 8UC1 of the same size.
[[nodiscard]] cv::Mat normalize_lighting(const cv::Mat& grey, const NormalizeParams& params);

}  // namespace minder::core::recognize
