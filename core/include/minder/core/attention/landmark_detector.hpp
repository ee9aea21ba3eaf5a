// The facial landmark seam: 68 iBUG points for a face box. Two implementations: dlib's
// 68-point shape predictor (the default) and OpenCV's FacemarkLBF (when an LBF model is set).
//
// An instance is not thread-safe (use one per thread) unless concurrent_fit() says that fit()
// may be called from several threads at once. Construction loads the model file
// (dlib's is ~100 MB and takes about a second): build one and keep it.
#pragma once

#include <minder/core/attention/face_model.hpp>

#include <memory>
#include <optional>
#include <string>
#include <string_view>

namespace minder::core::attention {

enum class LandmarkMethod { dlib, lbf };

struct LandmarkParams {
  LandmarkMethod method = LandmarkMethod::dlib;
  std::string dlib_model = "/usr/share/dlib/shape_predictor_68_face_landmarks.dat";
  // Cascades of the dlib model to run, 0 = all (the Debian model has 15). Fewer is faster and
  // slightly less precise: on the Helen subset 10 of 15 cost 2/3 of the time for NME 0.029
  // instead of 0.024 (`minder-eval headpose --cascades N` measures it).
  int dlib_cascades = 10;
  std::string lbf_model;  // lbfmodel.yaml; required for the lbf method
  // The box given to the fitter is the face box scaled about its centre by `box_scale` and moved
  // down by `box_shift` of its height, so detectors with looser or higher boxes than the model's
  // training boxes (dlib's frontal detector) can be matched.
  double box_scale = 1.0;
  double box_shift = 0.0;

  bool operator==(const LandmarkParams&) const = default;
};

class LandmarkDetector {
 public:
  virtual ~LandmarkDetector() = default;
  [[nodiscard]] virtual std::string_view name() const = 0;
  // Landmarks of the face in `box` (pixels of `grey`, an 8UC1 image); empty when the fit fails.
  [[nodiscard]] virtual std::optional<Landmarks> fit(const cv::Mat& grey, const cv::Rect2f& box) = 0;
  // True when fit() may run concurrently on one instance (the attention stage then fits
  // several faces of a frame in parallel).
  [[nodiscard]] virtual bool concurrent_fit() const { return false; }
};

// Throws std::runtime_error naming the file when the model cannot be loaded.
[[nodiscard]] std::unique_ptr<LandmarkDetector> create_landmark_detector(const LandmarkParams& params);

// The same, safe to share between threads: a detector without concurrent_fit() comes wrapped so
// that its fits run one at a time. For one model used by several stages and the enrolment.
[[nodiscard]] std::shared_ptr<LandmarkDetector> create_shared_landmark_detector(const LandmarkParams& params);

// The box handed to the fitter (see LandmarkParams::box_scale/box_shift).
[[nodiscard]] cv::Rect2f adapt_face_box(const cv::Rect2f& box, const LandmarkParams& params);

}  // namespace minder::core::attention
