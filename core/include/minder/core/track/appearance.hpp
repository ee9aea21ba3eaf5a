// Appearance cues of the particle filter (Fahn & Wang, Eq. 22-23), computed on a region of the
// frame: the colour cue on the face-colour probability image (or on intensity when the frame
// carries no colour), and the edge cue on the Sobel gradient. A candidate ellipse is sampled on
// a fixed grid inside it, each sample weighted by an Epanechnikov kernel, and the histograms are
// kept per quadrant of the ellipse (a coarse spatial layout: plain region histograms do not
// change when a candidate slides over a uniform face, which lets the estimate drift).
// Value types and pure functions; thread-safe.
#pragma once

#include <opencv2/core.hpp>

#include <vector>

namespace minder::core::track {

struct CueParams {
  int grid = 14;            // sample grid across the ellipse's bounding box (grid x grid)
  int level_bins = 16;      // bins of the colour-probability / intensity cue, per quadrant
  int edge_bins = 8;        // signed gradient orientation bins, per quadrant
  double roi_scale = 3.0;   // the cue maps cover the predicted box scaled by this

  bool operator==(const CueParams&) const = default;
};

// The face colour model: a hue-saturation histogram of the face's pixels on a colour frame;
// on a grey frame there is none and the cue map is the intensity itself.
struct FaceColourModel {
  bool colour = false;
  cv::Mat hs_hist;  // CV_32F 16x8, scaled so that its maximum back-projects to 255
};

// Learns the model from the inner ellipse of `box`. Blends into `previous` with `rate` when it
// is given with the same colour mode (rate 1 = replace).
[[nodiscard]] FaceColourModel learn_colour_model(const cv::Mat& image, const cv::Rect2f& box,
                                                 bool colour, const FaceColourModel* previous = nullptr,
                                                 double rate = 1.0);

// The per-pixel cue maps of one region (clipped to the image).
struct CueMaps {
  cv::Rect roi;       // where the maps sit in the image
  cv::Mat level;      // CV_8U: colour probability (colour model) or intensity (grey)
  cv::Mat edge_bin;   // CV_8U: orientation bin of the gradient
  cv::Mat edge_mag;   // CV_32F: gradient magnitude
};

[[nodiscard]] CueMaps compute_cue_maps(const cv::Mat& image, const cv::Rect& roi,
                                       const FaceColourModel& model, const CueParams& params);

// Histograms of one candidate ellipse (the one inscribed in `box`).
struct Signature {
  std::vector<float> colour;  // 4 quadrants x level_bins
  std::vector<float> edge;    // 4 quadrants x edge_bins
};

[[nodiscard]] Signature sample_signature(const CueMaps& maps, const cv::Rect2f& box,
                                         const CueParams& params);

// (1 - rate) a + rate b, per bin, after normalising both to unit mass.
void blend_signature(Signature& model, const Signature& observed, double rate);

// The region the cue maps of a box predicted at `box` should cover.
[[nodiscard]] cv::Rect cue_roi(const cv::Rect2f& box, double scale, const cv::Size& image);

// Intensity of any frame (BGR or grey) as CV_8U over `roi`.
[[nodiscard]] cv::Mat grey_roi(const cv::Mat& image, const cv::Rect& roi);

}  // namespace minder::core::track
