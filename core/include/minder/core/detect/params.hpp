// Parameters of every face-detection method, with the defaults the evaluation chose
// (docs/evaluation.md#detection). Value types; `DetectorParams::method` selects the method and the
// factory in <minder/core/detect/factory.hpp> reads only that method's part (and, for "fused",
// the parts it combines).
#pragma once

#include <minder/core/detect/skin_rules.hpp>

#include <optional>
#include <string>
#include <string_view>

namespace minder::core {

enum class DetectorMethod { haar, skin, dnn, hog, fused };
// How raw cascade hits become faces: OpenCV's groupRectangles (min_neighbors) or Fahn & Wang's
// clustering of hit centres with a scale-dependent threshold, then averaging overlaps.
enum class HaarGrouping { opencv, paper };

[[nodiscard]] std::string_view to_string(DetectorMethod method);
[[nodiscard]] std::optional<DetectorMethod> detector_method_from_string(std::string_view name);
[[nodiscard]] std::string_view to_string(HaarGrouping grouping);
[[nodiscard]] std::optional<HaarGrouping> haar_grouping_from_string(std::string_view name);

// Viola-Jones (as in Fahn & Wang) with an OpenCV cascade file.
struct HaarParams {
  std::string cascade = "/usr/share/opencv4/haarcascades/haarcascade_frontalface_default.xml";
  HaarGrouping grouping = HaarGrouping::opencv;
  double scale_factor = 1.1;     // pyramid step (the paper uses 1.25)
  int min_neighbors = 3;         // opencv grouping: hits per face; paper grouping: min cluster size
  double cluster_distance = 0.3; // paper grouping: centre distance threshold, in face widths
  int min_size = 40;             // smallest face searched, pixels (of the original image)
  double min_size_fraction = 0.0;// and at least this fraction of min(width, height); 0 = off
  double max_size_fraction = 1.0;// largest face searched, fraction of min(width, height)

  bool operator==(const HaarParams&) const = default;
};

// Skin colour (the multimodal paper): rule, cleaning, regions, ellipse face-ratio, 0.7/0.3 fusion.
struct SkinParams {
  SkinRule rule = SkinRule::ycrcb;  // the best pixel F1 and face rate of the rules (minder-eval skin)
  int pyramid_levels = 1;        // pyDown/pyrUp denoising passes before classification
  int median_kernel = 5;         // odd
  int morph_iterations = 1;      // erosion then dilation, 3x3
  double min_area_fraction = 0.0005;  // smallest region, fraction of the image area
  double min_ratio = 1.1;        // ellipse major/minor axis range of a face
  double max_ratio = 1.8;
  double colour_weight = 0.7;    // fusion of the colour score ...
  double geometry_weight = 0.3;  // ... with the geometry score
  double min_score = 0.6;        // fused score needed to report a region

  bool operator==(const SkinParams&) const = default;
};

// OpenCV's ResNet-10 SSD (TensorFlow): `model` = .pb, `config` = .pbtxt.
struct DnnParams {
  std::string model;             // empty = not configured (the factory refuses "dnn")
  std::string config;            // empty = `model` with .pb replaced by .pbtxt
  double min_confidence = 0.5;
  int input_size = 300;

  bool operator==(const DnnParams&) const = default;
};

// dlib's HOG frontal face detector.
struct HogParams {
  int upsample = 0;              // pyramid_up passes (each doubles the image; finds 40 px faces)
  double min_score = 0.0;        // SVM margin threshold

  bool operator==(const HogParams&) const = default;
};

// The default: a cascade proposes on a downscaled copy, the skin share and dlib's HOG (on a
// scaled crop, few pyramid levels) confirm (fused_detector.hpp gives the design,
// docs/evaluation.md#detection the figures).
struct FusedParams {
  std::string cascade = "/usr/share/opencv4/lbpcascades/lbpcascade_frontalface.xml";
  double proposal_scale = 1.0;   // the cascade scans the frame resized by this (<= 1; below 1
                                 // the smallest faces fall under the cascade's window)
  double scale_factor = 1.25;    // Fahn & Wang's pyramid step
  bool octave_scan = false;      // levels of scale >= 2 on halved copies: the same window step
                                 // relative to the face at every level (cascade_scanner.hpp);
                                 // cheaper, but coarser windows lose faces
  int coarse_stages = 8;         // > 0: levels of scale >= 2 scanned coarse-to-fine, these first
                                 // cascade stages on every other pixel first (cascade_scanner.hpp);
                                 // 0 = OpenCV's dense scan. 8: cheaper, the same faces found
  int small_coarse_stages = 0;   // > 0: the levels below scale 2 likewise, these first stages on
                                 // every 4th pixel, then the whole cascade on OpenCV's 2-pixel
                                 // grid near them; 0 = OpenCV's grid, every window (the coarse
                                 // first pass misses small faces, and tracks then switch)
  int min_neighbors = 0;         // 0 = every raw hit, grouped without a threshold; n = OpenCV grouping
  int min_size = 32;             // smallest face proposed, pixels of the original frame
  double min_size_fraction = 0.0;
  double max_size_fraction = 1.0;
  double min_skin_share = 0.1;   // colour frames: skin share of a proposal's or candidate's centre
  double skinless_min_score = 0.5;  // colour frames: the verifier margin a proposal with less skin
                                 // needs (>= verify_min_score); candidates need the skin
  double max_search_share = 0.5; // colour frames: scan only around skin while it covers less
  double verify_margin = 0.2;    // crop around a proposal for the verifier, in face widths
  int verify_size = 85;          // the crop is scaled so the proposal is this wide
  int verify_levels = 1;         // HOG pyramid levels scanned in the crop (0 = all); 1 = the
                                 // proposal's own scale (a second level found no more faces)
  double verify_min_score = 0.0; // verifier's SVM margin needed to confirm (dlib's own threshold)
  int direct_scan_pixels = 43200;// the verifier also scans the frame itself shrunk to at most this
                                 // many pixels (640x480 -> 240x180: faces >= 213 px), for faces the
                                 // proposer misses; cost bounded by the budget; 0 = off
  // Candidates (FaceDetector::scan only, colour frames): this cascade scans the search windows
  // too; its faces that the verifier did not confirm are candidates ("" = none).
  std::string candidate_cascade = "/usr/share/opencv4/haarcascades/haarcascade_frontalface_default.xml";
  int candidate_min_neighbors = 3;  // that scan's OpenCV grouping threshold
  // Where new faces are looked for (full scans), that cascade also scans a second grid of levels
  // halfway between its own, for faces whose size falls between two levels. Costs about one
  // more candidate pass per full scan on colour frames.
  bool candidate_between_levels = true;

  bool operator==(const FusedParams&) const = default;
};

struct DetectorParams {
  DetectorMethod method = DetectorMethod::fused;
  HaarParams haar;
  SkinParams skin;
  DnnParams dnn;
  HogParams hog;
  FusedParams fused;

  bool operator==(const DetectorParams&) const = default;
};

}  // namespace minder::core
