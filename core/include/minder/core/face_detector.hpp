// The face detector seam: every method (Viola–Jones, skin colour, DNN, HOG, fused) implements
// this interface, and the factory in <minder/core/detect/factory.hpp> builds one from its Params.
// An instance is not thread-safe: use one per thread (the perception strand owns its own).
#pragma once

#include <minder/core/types.hpp>

#include <string_view>
#include <vector>

namespace minder::core {

// A part of the search: faces inside `roi` whose detector window is `min_size`..`max_size`
// pixels wide (0 = the detector's own limit). The sizes are a bound a method that scans scales
// uses to skip work; a method that cannot may report faces of other sizes too.
// `new_faces` false: a window around a live track, scanned to correct that track rather than to
// find faces no track holds; a method may search it more lightly (the fused detector's
// candidates: one grid of cascade levels, no verifier check; fused_detector.hpp).
struct ScanSlice {
  cv::Rect roi;
  int min_size = 0;
  int max_size = 0;
  bool new_faces = true;
};

// What one scan found. `faces` are what detect() reports. `candidates` are places where the
// method saw a face it could not confirm (the fused detector, on colour frames: a face its
// second cascade found with enough skin that the verifier did not confirm), in the faces' box
// convention, none overlapping a reported face. A candidate is not a face: trust one only when it recurs
// (the tracker's candidate births, CandidateBirthParams in track/tracker.hpp). Most methods report none.
struct ScanResult {
  std::vector<Detection> faces;
  std::vector<Detection> candidates;
};

class FaceDetector {
 public:
  virtual ~FaceDetector() = default;
  [[nodiscard]] virtual std::string_view name() const = 0;
  // Faces anywhere in `image` (BGR or grey).
  [[nodiscard]] virtual std::vector<Detection> detect(const cv::Mat& image) = 0;
  // Faces inside `regions` only (the tracker's search windows), boxes in full-image coordinates,
  // a face seen through two overlapping regions reported once. Regions are clipped to the image.
  [[nodiscard]] virtual std::vector<Detection> detect(const cv::Mat& image,
                                                      const std::vector<cv::Rect>& regions) = 0;
  // The same for slices: region mode with face-size bounds. Default: the bounds are ignored
  // (one slice covering the whole image is detect(image)).
  [[nodiscard]] virtual std::vector<Detection> detect(const cv::Mat& image,
                                                      const std::vector<ScanSlice>& slices);
  // detect(image, slices) and the candidates of the same scan. Default: no candidates.
  [[nodiscard]] virtual ScanResult scan(const cv::Mat& image, const std::vector<ScanSlice>& slices);
  // A full scan of an image of `size` cut into at most `pieces` slices of similar cost that
  // together cover every position and face size detect(image) covers, so that one slice per
  // frame spreads the scan over several frames (a face on a slice border may be found twice).
  // Default: one slice, the whole image.
  [[nodiscard]] virtual std::vector<ScanSlice> plan_sweep(cv::Size size, int pieces) const;
};

}  // namespace minder::core
