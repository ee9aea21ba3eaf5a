// A person's clothing as the head camera sees it: the torso below a tracked face, described by
// colour histograms in horizontal stripes, learned while the face is tracked and compared with
// the Bhattacharyya coefficient.
//
// Colour: each pixel falls in one bin of a quantised HSV space. A pixel with enough saturation
// and brightness gets a hue × saturation bin (brightness is left out: a shirt in the shade keeps
// its hue and, to the camera's quantisation, its saturation); a grey, black or white pixel, whose
// hue is noise, gets one of a few value bins instead. The torso is split into `stripes` bands from
// top to bottom, each with its own histogram, so a striped shirt differs from a plain one of the
// same colours and a shirt from a shirt-coloured wall above trousers of another colour.
//
// Pure functions over value types, and BodyModel with explicit state (not thread-safe: one
// owner). No Asio.
#pragma once

#include <optional>
#include <vector>

#include <opencv2/core.hpp>

namespace minder::core::people {

struct AppearanceParams {
  int hue_bins = 12;
  int saturation_bins = 3;
  int value_bins = 4;        // for the achromatic pixels only
  int min_saturation = 60;   // 0–255: below, a pixel's hue is noise and it counts as grey
  int min_value = 45;        // 0–255: below, too dark for a hue (black)
  // Horizontal bands of the body box, top to bottom: with the default geometry two on the shirt
  // and one on the trousers, so a lemon shirt in the shade over grey trousers is not an olive
  // one over blue jeans.
  int stripes = 3;
};

// Where the body box lies relative to a face box, in face sizes: below the chin by `gap_faces`
// (the neck), `height_faces` tall and `width_faces` wide, centred under the face. With a face
// box of 18 cm: from the shoulders to mid-thigh (chin to hip is about three face boxes), and
// inside the shoulders, so a person standing before a wall shows little of it.
struct TorsoGeometry {
  double gap_faces = 0.4;
  double height_faces = 4.5;
  double width_faces = 1.6;
};

// The torso box below `face` (not clipped: the describing functions clip it to the image).
[[nodiscard]] cv::Rect2f torso_box(const cv::Rect2f& face, const TorsoGeometry& geometry = {});
// The face box a torso box of that geometry lies below (torso_box's inverse).
[[nodiscard]] cv::Rect2f face_above(const cv::Rect2f& torso, const TorsoGeometry& geometry = {});

// An image reduced to colour bins, once per frame, shared by every model and search on it.
struct BinnedImage {
  cv::Mat1w bins;      // one bin index per pixel
  int bin_count = 0;
};
[[nodiscard]] BinnedImage bin_colours(const cv::Mat& bgr, const AppearanceParams& params = {});

// Normalised histograms per stripe (each sums to 1); an empty stripe was not seen (under half of
// it inside the image).
struct BodyAppearance {
  std::vector<std::vector<float>> stripes;
  [[nodiscard]] bool seen() const;  // at least one stripe
};

// The appearance inside `box` (clipped to the image); stripes are cut from the unclipped box.
[[nodiscard]] BodyAppearance describe(const BinnedImage& image, const cv::Rect2f& box, const AppearanceParams& params = {});

// Mean Bhattacharyya coefficient over the stripes seen in both, 0–1 (1 = the same colours);
// 0 when they share no stripe.
[[nodiscard]] double similarity(const BodyAppearance& a, const BodyAppearance& b);

// Whose clothes a view shows, among several people's appearances: the most similar, when it is
// similar enough and ahead of the runner-up by `margin` (two people in much the same clothes are
// told apart by neither). nullopt otherwise. The defaults trade some confirmations for fewer
// wrong ones: a person whose identity is in doubt is never followed.
struct IdentifyParams {
  double min_similarity = 0.8;
  double margin = 0.1;
};
[[nodiscard]] std::optional<std::size_t> identify(const BodyAppearance& view, const std::vector<const BodyAppearance*>& people,
                                                  const IdentifyParams& params = {});

struct LearningParams {
  // Each new view weighs this much in the model once it is established (the mean of the views
  // before): slow enough that a brief occluder leaves little trace, fast enough for lighting
  // that changes as the person walks.
  double rate = 0.1;
  int min_samples = 3;          // views before the model is ready to match with
  // Once ready, a view that agrees less than this with the model is not learned (something is
  // in front of the torso, or the face box belongs to someone else) ...
  double min_agreement = 0.55;
  // ... unless this many views in a row disagree: the person has changed (a jacket), so the
  // model starts again from the view.
  int relearn_after = 15;
};

// A person's torso appearance, learned from the views under their tracked face.
class BodyModel {
 public:
  explicit BodyModel(LearningParams params = {}) : params_(params) {}

  // Learns one view (see LearningParams). Returns whether the view was taken into the model.
  bool learn(const BodyAppearance& view);
  [[nodiscard]] const BodyAppearance& appearance() const { return appearance_; }
  [[nodiscard]] int samples() const { return samples_; }
  [[nodiscard]] bool ready() const { return samples_ >= params_.min_samples; }

 private:
  LearningParams params_;
  BodyAppearance appearance_;
  int samples_ = 0;
  int disagreements_ = 0;
};

}  // namespace minder::core::people
