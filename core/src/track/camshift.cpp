#include <minder/core/track/camshift.hpp>

#include <minder/core/detect/skin_rules.hpp>
#include <minder/core/track/appearance.hpp>
#include <minder/core/track/cues.hpp>

#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

#include <algorithm>

namespace minder::core::track {
namespace {

cv::Point2f centre(const cv::Rect2f& r) { return {r.x + r.width / 2, r.y + r.height / 2}; }

cv::Mat inner_ellipse(const cv::Size& size, const cv::Rect2f& box) {
  cv::Mat mask(size, CV_8U, cv::Scalar(0));
  cv::ellipse(mask, cv::RotatedRect(centre(box), {box.width * 0.8f, box.height * 0.8f}, 0), cv::Scalar(255),
              cv::FILLED);
  return mask;
}

class Camshift final : public TargetTracker {
 public:
  explicit Camshift(const CamshiftParams& p) : p_(p) {}

  void reset(const cv::Mat& image, const cv::Rect2f& box, double t) override {
    const cv::Rect face = cv::Rect(box) & bounds(image);
    colour_ = image.channels() == 3 && face.area() > 0 && has_colour(image(face));
    hist_ = learn(image, box);
    box_ = box;
    window_ = face;
    velocity_ = {0, 0};
    t_ = t;
    reference_mass_ = 0.0;
    reference_mass_ = mass(probability(image, face), cv::Rect2f(box.x - face.x, box.y - face.y, box.width, box.height));
    appearance_ = 1.0;
  }

  std::optional<TargetEstimate> step(const cv::Mat& image, double t, bool occlusion) override {
    occlusion_ = occlusion;
    if (hist_.empty() || window_.area() <= 0) return std::nullopt;
    const cv::Rect roi = cue_roi(box_, p_.search_scale, image.size());
    if (roi.area() <= 0) return std::nullopt;
    const cv::Mat prob = probability(image, roi);
    cv::Rect window = (window_ & roi) - roi.tl();
    if (window.area() <= 0) return std::nullopt;
    cv::CamShift(prob, window,
                 cv::TermCriteria(cv::TermCriteria::EPS | cv::TermCriteria::COUNT, p_.max_iterations, p_.epsilon_px));
    if (window.area() <= 0) return std::nullopt;
    const cv::Rect2f wf(window);
    const cv::Point2f c = centre(wf) + cv::Point2f(roi.tl());
    const cv::Rect2f box(c.x - box_.width / 2, c.y - box_.height / 2, box_.width, box_.height);
    const double dt = t > t_ ? t - t_ : 1.0 / 30.0;
    velocity_ = (c - centre(box_)) * static_cast<float>(1.0 / dt);
    appearance_ = skin_share(image, box, prob, roi);
    if (appearance_ < (colour_ ? p_.min_skin_share : p_.min_grey_mass_ratio)) return std::nullopt;
    box_ = box;
    window_ = window + roi.tl();
    t_ = t;
    return TargetEstimate{box_, std::min(1.0, appearance_), true};
  }

  void correct(const cv::Mat& image, const cv::Rect2f& box, double t) override {
    cv::Mat fresh = learn(image, box);
    if (!fresh.empty() && !hist_.empty()) {
      hist_ = hist_ * (1.0 - p_.detection_adapt) + fresh * p_.detection_adapt;
      cv::normalize(hist_, hist_, 0, 255, cv::NORM_MINMAX);
    }
    box_ = box;
    window_ = cv::Rect(box) & bounds(image);
    t_ = t;
  }

  double appearance_at(const cv::Mat& image, const cv::Rect2f& box) const override {
    const cv::Mat fresh = learn(image, box);
    if (fresh.empty() || hist_.empty()) return 0.0;
    return bhattacharyya(std::span<const float>(hist_.ptr<float>(), hist_.total()),
                         std::span<const float>(fresh.ptr<float>(), fresh.total()));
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
  static cv::Rect bounds(const cv::Mat& image) { return {0, 0, image.cols, image.rows}; }

  // The 1-D histogram CAMSHIFT tracks: hue of the face's skin pixels, or intensity on grey.
  [[nodiscard]] cv::Mat learn(const cv::Mat& image, const cv::Rect2f& box) const {
    const cv::Rect roi = cv::Rect(box) & bounds(image);
    if (roi.area() <= 0) return {};
    cv::Mat mask = inner_ellipse(roi.size(), cv::Rect2f(box.x - roi.x, box.y - roi.y, box.width, box.height));
    cv::Mat hist;
    if (colour_) {
      cv::Mat hsv, valid;
      cv::cvtColor(image(roi), hsv, cv::COLOR_BGR2HSV);
      cv::inRange(hsv, cv::Scalar(0, p_.min_saturation, p_.min_value), cv::Scalar(180, 255, 255), valid);
      mask &= valid;
      cv::Mat skin = skin_mask(image(roi), SkinRule::uv_nonlinear);
      // Skin pixels when there are enough of them; otherwise the whole valid face ellipse.
      if (cv::countNonZero(mask & skin) > cv::countNonZero(mask) / 10) mask &= skin;
      const int channels[] = {0};
      const int sizes[] = {p_.hue_bins};
      const float range[] = {0, 180};
      const float* ranges[] = {range};
      cv::calcHist(&hsv, 1, channels, mask, hist, 1, sizes, ranges);
    } else {
      const cv::Mat grey = grey_roi(image, roi);
      const int channels[] = {0};
      const int sizes[] = {p_.grey_bins};
      const float range[] = {0, 256};
      const float* ranges[] = {range};
      cv::calcHist(&grey, 1, channels, mask, hist, 1, sizes, ranges);
    }
    cv::normalize(hist, hist, 0, 255, cv::NORM_MINMAX);
    return hist;
  }

  [[nodiscard]] cv::Mat probability(const cv::Mat& image, const cv::Rect& roi) const {
    cv::Mat prob;
    const int channels[] = {0};
    if (colour_) {
      cv::Mat hsv, valid;
      cv::cvtColor(image(roi), hsv, cv::COLOR_BGR2HSV);
      const float range[] = {0, 180};
      const float* ranges[] = {range};
      cv::calcBackProject(&hsv, 1, channels, hist_, prob, ranges);
      cv::inRange(hsv, cv::Scalar(0, p_.min_saturation, p_.min_value), cv::Scalar(180, 255, 255), valid);
      prob &= valid;
    } else {
      const cv::Mat grey = grey_roi(image, roi);
      const float range[] = {0, 256};
      const float* ranges[] = {range};
      cv::calcBackProject(&grey, 1, channels, hist_, prob, ranges);
    }
    return prob;
  }

  [[nodiscard]] static double mass(const cv::Mat& prob, const cv::Rect2f& box_in_prob) {
    const cv::Rect r = cv::Rect(box_in_prob) & cv::Rect(0, 0, prob.cols, prob.rows);
    if (r.area() <= 0) return 0.0;
    return cv::mean(prob(r), inner_ellipse(r.size(), box_in_prob - cv::Point2f(r.tl())))[0];
  }

  // The hand-back test's statistic: the share of skin pixels (colour) or the back-projection
  // mass relative to the detection's (grey) inside the window's inner ellipse.
  [[nodiscard]] double skin_share(const cv::Mat& image, const cv::Rect2f& box, const cv::Mat& prob,
                                  const cv::Rect& roi) const {
    if (!colour_) {
      return reference_mass_ > 0.0 ? mass(prob, box - cv::Point2f(roi.tl())) / reference_mass_ : 0.0;
    }
    const cv::Rect r = cv::Rect(box) & bounds(image);
    if (r.area() <= 0) return 0.0;
    const cv::Mat inside = inner_ellipse(r.size(), box - cv::Point2f(r.tl()));
    const cv::Mat skin = skin_mask(image(r), SkinRule::uv_nonlinear) & inside;
    const int total = cv::countNonZero(inside);
    return total > 0 ? double(cv::countNonZero(skin)) / total : 0.0;
  }

  CamshiftParams p_;
  bool colour_ = false;
  cv::Mat hist_;
  cv::Rect2f box_;
  cv::Rect window_;
  cv::Point2f velocity_;
  double t_ = 0.0;
  double reference_mass_ = 0.0;
  double appearance_ = 0.0;
  bool occlusion_ = false;
};

}  // namespace

std::unique_ptr<TargetTracker> make_camshift_tracker(const CamshiftParams& params) {
  return std::make_unique<Camshift>(params);
}

}  // namespace minder::core::track
