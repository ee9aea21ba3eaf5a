#include <minder/core/track/correlation_tracker.hpp>

#include <minder/core/detect/grouping.hpp>
#include <minder/core/detect/skin_rules.hpp>
#include <minder/core/track/cues.hpp>

#include <opencv2/tracking.hpp>

#include <algorithm>

namespace minder::core::track {
namespace {

constexpr double kDefaultDt = 1.0 / 30.0;

cv::Point2f centre(const cv::Rect2f& r) { return {r.x + r.width / 2, r.y + r.height / 2}; }

class CorrelationTracker final : public TargetTracker {
 public:
  explicit CorrelationTracker(const CorrelationParams& p) : p_(p) {}

  void reset(const cv::Mat& image, const cv::Rect2f& box, double t) override {
    const cv::Rect face = cv::Rect(box) & cv::Rect(0, 0, image.cols, image.rows);
    colour_ = image.channels() == 3 && face.area() > 0 && has_colour(image(face));
    colour_model_ = learn_colour_model(image, box, colour_);
    model_ = signature_at(image, box);
    velocity_ = {0, 0};
    train(image, box);
    t_ = t;
  }

  std::optional<TargetEstimate> step(const cv::Mat& image, double t, bool occlusion) override {
    const double dt = t > t_ ? t - t_ : kDefaultDt;
    occlusion_ = occlusion;
    t_ = t;
    cv::Rect found;
    const bool ok = filter_ && filter_->update(image, found) && found.area() > 0;
    cv::Rect2f next;
    if (ok) {
      // The filter's box is square-ish around its own template; keep the face box's aspect.
      const cv::Point2f c = centre(cv::Rect2f(found));
      const float w = static_cast<float>(found.width);
      const float h = w * aspect_;
      next = {c.x - w / 2, c.y - h / 2, w, h};
      const cv::Point2f inst = (c - centre(box_)) * static_cast<float>(1.0 / dt);
      velocity_ = velocity_ * static_cast<float>(p_.velocity_smoothing) +
                  inst * static_cast<float>(1.0 - p_.velocity_smoothing);
    } else {
      const cv::Point2f shift = velocity_ * static_cast<float>(dt);
      next = {box_.x + shift.x, box_.y + shift.y, box_.width, box_.height};
    }
    box_ = next;
    appearance_ = appearance_at(image, box_);
    return TargetEstimate{box_, appearance_, ok};
  }

  void correct(const cv::Mat& image, const cv::Rect2f& box, double t) override {
    const auto g = static_cast<float>(p_.detection_gain);
    const cv::Point2f c = centre(box_) + (centre(box) - centre(box_)) * g;
    const float w = box_.width + (box.width - box_.width) * g;
    const float h = box_.height + (box.height - box_.height) * g;
    colour_model_ = learn_colour_model(image, box, colour_, &colour_model_, p_.detection_adapt);
    blend_signature(model_, signature_at(image, box), p_.detection_adapt);
    const cv::Rect2f corrected(c.x - w / 2, c.y - h / 2, w, h);
    if (iou(corrected, box_) < p_.retrain_below_iou) train(image, corrected);
    t_ = t;
  }

  double appearance_at(const cv::Mat& image, const cv::Rect2f& box) const override {
    const Signature s = signature_at(image, box);
    return (1.0 - p_.edge_weight) * bhattacharyya(model_.colour, s.colour) +
           p_.edge_weight * bhattacharyya(model_.edge, s.edge);
  }

  TargetSnapshot snapshot() const override {
    TargetSnapshot s;
    s.box = box_;
    s.velocity = velocity_;
    s.appearance = appearance_;
    s.passes = 1;
    s.occlusion_mode = occlusion_;
    return s;
  }

 private:
  [[nodiscard]] Signature signature_at(const cv::Mat& image, const cv::Rect2f& box) const {
    const CueMaps maps = compute_cue_maps(image, cue_roi(box, 1.3, image.size()), colour_model_, p_.cues);
    return sample_signature(maps, box, p_.cues);
  }

  // A fresh filter on `box` (clipped to the image: the filters refuse boxes that leave it).
  void train(const cv::Mat& image, const cv::Rect2f& box) {
    box_ = box;
    aspect_ = box.width > 0 ? box.height / box.width : 1.f;
    appearance_ = 1.0;
    const cv::Rect r = cv::Rect(box) & cv::Rect(0, 0, image.cols, image.rows);
    filter_.reset();
    if (r.width < 2 || r.height < 2) return;
    filter_ = cv::TrackerCSRT::create();
    filter_->init(image, r);
  }

  CorrelationParams p_;
  cv::Ptr<cv::Tracker> filter_;
  bool colour_ = false;
  FaceColourModel colour_model_;
  Signature model_;
  cv::Rect2f box_;
  float aspect_ = 1.f;
  cv::Point2f velocity_;
  double t_ = 0.0;
  double appearance_ = 0.0;
  bool occlusion_ = false;
};

}  // namespace

std::unique_ptr<TargetTracker> make_correlation_tracker(const CorrelationParams& params) {
  return std::make_unique<CorrelationTracker>(params);
}

}  // namespace minder::core::track
