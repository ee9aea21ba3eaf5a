#pragma once

#include "cascade_scanner.hpp"
#include "dnn_detector.hpp"
#include "hog_detector.hpp"
#include "region_detector.hpp"

#include <optional>

namespace minder::core::detail {

// The default detector: propose cheaply on a small image, then confirm each proposal where it is.
//  0. The region is converted to grey once; the proposer scans a copy resized by
//     `proposal_scale` (a face of min_size pixels is still as wide as the cascade's window
//     there), so its cost falls with the square of the scale.
//  1. Colour frames: while the skin around which a face could be (UV nonlinear rule, clearly red,
//     at half resolution, grown by half a face) covers less than `max_search_share` of the
//     region, the cascade scans only those windows; otherwise (crowds, skin-toned walls) the
//     whole region once, as on grey frames.
//  2. The cascade (LBP frontal by default: a quarter of Haar's cost) proposes: every window it
//     accepts, clustered by Fahn & Wang's grouping (min_neighbors = 0), or OpenCV's grouping.
//     Proposals are mapped back to full-resolution coordinates. With `coarse_stages` the levels
//     of faces >= twice the window are scanned coarse-to-fine, with `small_coarse_stages` the
//     smaller ones too (CascadeScanner::raw_hits).
//  3. On colour frames a proposal whose centre holds too little skin needs a higher verifier
//     margin (`skinless_min_score`) than one with skin: skin is evidence, not a veto.
//  4. The proposal's neighbourhood is cropped from the full-resolution image, scaled so the
//     proposal is `verify_size` wide, and dlib's HOG detector scans only `verify_levels`
//     pyramid levels of that crop: it must find a face overlapping the proposal. The scale is
//     known, so the few levels around it are all that need scanning; the two detectors' errors
//     are largely independent (local binary patterns vs gradient orientation).
//  5. Direct pass (detect() of the whole image without size bounds only; not scan() nor
//     windows, the tracker's paths): dlib's detector
//     also scans the region itself, shrunk to at most `direct_scan_pixels`: the faces the
//     proposer missed and dlib finds alone (turned, at the frame's edge, filling the frame).
//     Its cost is bounded by the pixel budget; it covers faces of at least 80 px over the
//     shrink scale. Duplicates of confirmed proposals are suppressed (best score kept).
//  6. With the SSD model configured (DnnParams::model), its faces above its own confidence join
//     where the direct pass runs, where no face found so far is the same face.
// Box = the verifier's (tight, like the ground truth), score = verifier's margin mapped to (0,1).
// Candidates (scan, colour frames only): a second cascade (`candidate_cascade`, Haar frontal by
// default: it accepts faces turned a little, which neither the LBP proposer nor dlib's HOG does)
// scans the same search windows; its faces with enough centre skin that overlap no confirmed
// face are the candidates, boxes mapped to the verifier's convention (candidate_to_verifier_box)
// and re-centred on the verifier's best window at their scale, even a sub-threshold one
// (placed_candidate: on a turned face the cascade's box sits toward the visible cheek).
// Where new faces are looked for (ScanSlice::new_faces, the tracker's full scans) the candidate
// cascade also scans a second grid of levels, offset by half a step from the first, which adds
// only the faces the first missed, and a candidate with no verifier window down to that margin
// is dropped. In windows around live tracks the search stays the plain one.
// On grey frames there is no skin cue and no candidate. detect() skips this step.
// Not thread-safe.
class FusedDetector final : public RegionDetector {
 public:
  // Throws std::invalid_argument for out-of-range parameters or an unreadable cascade or model.
  // `network` with a model: its faces join the direct pass's (step 6 above).
  explicit FusedDetector(const FusedParams& params, const DnnParams& network = {});
  [[nodiscard]] std::string_view name() const override { return "fused"; }
  [[nodiscard]] std::vector<Detection> detect_roi(const cv::Mat& image, const cv::Rect& roi) override;
  [[nodiscard]] std::vector<Detection> detect_sized(const cv::Mat& image, const cv::Rect& roi, int min_size,
                                                    int max_size) override;
  [[nodiscard]] ScanResult scan_sized(const cv::Mat& image, const cv::Rect& roi, int min_size, int max_size,
                                      bool new_faces) override;
  // Scale levels grouped into slices of similar cascade cost (windows scanned), from the largest
  // faces (cheap, many levels in one whole-frame slice) to the smallest (one level cut into
  // overlapping horizontal bands, each as tall as a face more than its share); see the .cpp.
  [[nodiscard]] std::vector<ScanSlice> plan_sweep(cv::Size size, int pieces) const override;

 private:
  // dlib's detector over `roi` shrunk to at most `direct_scan_pixels` pixels, faces at least
  // min_face and (max_size > 0, a slice's bound) at most max_size wide, in `image` coordinates.
  [[nodiscard]] std::vector<Detection> direct_faces(const cv::Mat& image, const cv::Rect& roi, int min_face,
                                                    int max_size);
  [[nodiscard]] std::vector<cv::Rect> search_windows(const cv::Mat& bgr, int min_face) const;
  [[nodiscard]] std::vector<Detection> propose(const cv::Mat& small, const cv::Rect& window,
                                               int min_face, int max_face);
  // The verifier's strongest hit of margin >= `min_margin` that confirms `box` (centre inside,
  // similar width), in `image` coordinates.
  [[nodiscard]] std::optional<Detection> best_verifier_hit(const cv::Mat& image, const cv::Rect2f& box,
                                                           double min_margin);
  // `candidate` (in the verifier's convention) re-centred on the verifier's best window at its
  // scale, even one below the confirming margin; its size is kept. nullopt when the verifier has
  // no window there even at that margin.
  [[nodiscard]] std::optional<Detection> placed_candidate(const cv::Mat& image, Detection candidate);
  // The candidate cascade's faces in `window`, in the verifier's convention: its scan of `small`
  // (the proposal_scale copy), plus, when `between` is not empty, the faces only its scan of
  // `between` finds (`small` resized so that its levels fall halfway between the first scan's).
  [[nodiscard]] std::vector<Detection> candidate_hits(const cv::Mat& small, const cv::Mat& between,
                                                      const cv::Rect& window, int min_face, int max_face);
  // `scan_grey(grey, params)` over `window` (full-image coordinates) of `small`, a copy of the
  // image resized by `scale`, faces min_face..max_face wide (full-image pixels), boxes mapped
  // back to the full image.
  template <class Scan>
  std::vector<Detection> scan_window(const cv::Mat& small, double scale, const cv::Rect& window, int min_face,
                                     int max_face, Scan scan_grey, double scale_factor, int min_neighbors);
  // detect_sized; with `candidates`, the candidate cascade's faces go there (`new_faces` as in
  // ScanSlice).
  [[nodiscard]] std::vector<Detection> run(const cv::Mat& image, const cv::Rect& roi, int min_size, int max_size,
                                           std::vector<Detection>* candidates, bool new_faces);

  FusedParams params_;
  CascadeScanner proposer_;
  HogScanner verifier_;
  HogScanner direct_;  // the direct pass: every pyramid level
  std::optional<DnnDetector> network_;  // the optional SSD, when detector.dnn_model is set
  std::optional<CascadeScanner> second_;  // the candidate cascade, when configured
};

// A candidate cascade's box in the verifier's (dlib's) convention, a square: the median relation
// of the two boxes over the faces both found (see the .cpp).
[[nodiscard]] cv::Rect2f candidate_to_verifier_box(const cv::Rect2f& box);

// Skin share (UV nonlinear rule) of the central half of `box` in a BGR image: cheeks, nose and
// mouth, not hair or background. 0 when the box misses the image.
[[nodiscard]] double centre_skin_share(const cv::Mat& bgr, const cv::Rect2f& box);

// A box found in an image resized by `scale`, in the coordinates of the original image whose
// origin is `offset` (the region's corner).
[[nodiscard]] cv::Rect2f unscale_box(const cv::Rect2f& box, double scale, cv::Point2f offset);

}  // namespace minder::core::detail
