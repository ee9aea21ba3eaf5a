#include "landmark_detectors.hpp"

#include <mutex>
#include <stdexcept>

namespace minder::core::attention {
namespace {

// Serialises fit() of a detector that keeps scratch state (OpenCV's Facemark), so callers on
// different threads can share it; concurrent_fit() stays false, so nobody fans fits out on it.
class SerializedLandmarks final : public LandmarkDetector {
 public:
  explicit SerializedLandmarks(std::unique_ptr<LandmarkDetector> inner) : inner_(std::move(inner)) {}
  std::string_view name() const override { return inner_->name(); }
  std::optional<Landmarks> fit(const cv::Mat& grey, const cv::Rect2f& box) override {
    std::lock_guard lock(mutex_);
    return inner_->fit(grey, box);
  }

 private:
  std::mutex mutex_;
  std::unique_ptr<LandmarkDetector> inner_;
};

}  // namespace

std::unique_ptr<LandmarkDetector> create_landmark_detector(const LandmarkParams& params) {
  switch (params.method) {
    case LandmarkMethod::dlib: return make_dlib_landmarks(params);
    case LandmarkMethod::lbf: return make_lbf_landmarks(params);
  }
  throw std::invalid_argument("unknown landmark method");
}

std::shared_ptr<LandmarkDetector> create_shared_landmark_detector(const LandmarkParams& params) {
  auto d = create_landmark_detector(params);
  if (d->concurrent_fit()) return d;
  return std::make_shared<SerializedLandmarks>(std::move(d));
}

cv::Rect2f adapt_face_box(const cv::Rect2f& box, const LandmarkParams& params) {
  const float s = static_cast<float>(params.box_scale);
  const cv::Point2f c(box.x + box.width / 2.f, box.y + box.height * (0.5f + static_cast<float>(params.box_shift)));
  return {c.x - box.width * s / 2.f, c.y - box.height * s / 2.f, box.width * s, box.height * s};
}

}  // namespace minder::core::attention
