// dlib's 68-point shape predictor. The only translation unit that includes dlib's image and
// shape-predictor headers (they are slow to compile). cv_image wraps the cv::Mat without a copy.
#include "landmark_detectors.hpp"

#include <dlib/image_processing/shape_predictor.h>
#include <dlib/opencv/cv_image.h>
#include <dlib/serialize.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace minder::core::attention {
namespace {

// Reads the predictor, keeping only its first `cascades` cascades (0 = all). The fit's cost is
// memory-bound over the cascades' tree leaves, so fewer cascades is proportionally faster, at
// the price of the last, finest refinements. The model file stores (version, initial shape,
// forests, anchor indices, deltas) per cascade; the truncated parts are re-serialised in that
// format and read back, as dlib offers no other way to build a predictor from them.
dlib::shape_predictor load_predictor(const std::string& file, int cascades) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open dlib shape predictor '" + file + "'");
  int version = 0;
  dlib::matrix<float, 0, 1> initial_shape;
  std::vector<std::vector<dlib::impl::regression_tree>> forests;
  std::vector<std::vector<unsigned long>> anchor_idx;
  std::vector<std::vector<dlib::vector<float, 2>>> deltas;
  dlib::deserialize(version, in);
  dlib::deserialize(initial_shape, in);
  dlib::deserialize(forests, in);
  dlib::deserialize(anchor_idx, in);
  dlib::deserialize(deltas, in);
  if (cascades > 0 && static_cast<std::size_t>(cascades) < forests.size()) {
    forests.resize(static_cast<std::size_t>(cascades));
    anchor_idx.resize(static_cast<std::size_t>(cascades));
    deltas.resize(static_cast<std::size_t>(cascades));
  }
  std::stringstream buf;
  dlib::serialize(version, buf);
  dlib::serialize(initial_shape, buf);
  dlib::serialize(forests, buf);
  dlib::serialize(anchor_idx, buf);
  dlib::serialize(deltas, buf);
  dlib::shape_predictor predictor;
  dlib::deserialize(predictor, buf);
  return predictor;
}

class DlibLandmarkDetector final : public LandmarkDetector {
 public:
  explicit DlibLandmarkDetector(const LandmarkParams& params) : params_(params) {
    try {
      predictor_ = load_predictor(params.dlib_model, params.dlib_cascades);
    } catch (const std::exception& e) {
      throw std::runtime_error("cannot load dlib shape predictor '" + params.dlib_model + "': " + e.what());
    }
    if (predictor_.num_parts() != kLandmarkCount)
      throw std::runtime_error("dlib shape predictor '" + params.dlib_model + "' has " +
                               std::to_string(predictor_.num_parts()) + " parts, expected 68");
  }

  std::string_view name() const override { return "dlib"; }
  // dlib's shape_predictor::operator() is const and keeps no scratch state.
  bool concurrent_fit() const override { return true; }

  std::optional<Landmarks> fit(const cv::Mat& grey, const cv::Rect2f& box) override {
    CV_Assert(grey.type() == CV_8UC1);
    const cv::Rect2f b = adapt_face_box(box, params_);
    if (b.width < 4.f || b.height < 4.f) return std::nullopt;
    const dlib::cv_image<unsigned char> img(grey);
    const dlib::rectangle rect(static_cast<long>(b.x), static_cast<long>(b.y),
                               static_cast<long>(b.x + b.width), static_cast<long>(b.y + b.height));
    const dlib::full_object_detection shape = predictor_(img, rect);
    Landmarks out;
    for (std::size_t i = 0; i < out.size(); ++i)
      out[i] = cv::Point2f(static_cast<float>(shape.part(i).x()), static_cast<float>(shape.part(i).y()));
    return out;
  }

 private:
  LandmarkParams params_;
  dlib::shape_predictor predictor_;
};

}  // namespace

std::unique_ptr<LandmarkDetector> make_dlib_landmarks(const LandmarkParams& params) {
  return std::make_unique<DlibLandmarkDetector>(params);
}

}  // namespace minder::core::attention
