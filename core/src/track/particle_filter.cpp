#include <minder/core/track/particle_filter.hpp>

#include <minder/core/detect/skin_rules.hpp>
#include <minder/core/track/cues.hpp>
#include <minder/core/track/silence_bridge.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

namespace minder::core::track {
namespace {

constexpr double kDefaultDt = 1.0 / 30.0;

cv::Point2f centre(const cv::Rect2f& r) { return {r.x + r.width / 2, r.y + r.height / 2}; }

cv::Rect2f at(cv::Point2f c, float w, float h) { return {c.x - w / 2, c.y - h / 2, w, h}; }

struct Scored {
  cv::Rect2f box;
  double m = 0.0;           // Eq. (29)
  double appearance = 0.0;  // colour and edge only
  double weight = 0.0;
};

class ParticleFilter final : public TargetTracker {
 public:
  ParticleFilter(const ParticleFilterParams& p, std::uint64_t seed)
      : p_(p), history_(static_cast<std::size_t>(std::max(1, p.motion_history))), rng_(seed) {}

  void reset(const cv::Mat& image, const cv::Rect2f& box, double t) override {
    const cv::Rect face = cv::Rect(box) & cv::Rect(0, 0, image.cols, image.rows);
    colour_ = image.channels() == 3 && face.area() > 0 && has_colour(image(face));
    colour_model_ = learn_colour_model(image, box, colour_);
    const CueMaps maps = compute_cue_maps(image, cue_roi(box, 1.3, image.size()), colour_model_, p_.cues);
    model_ = sample_signature(maps, box, p_.cues);
    box_ = box;
    velocity_ = {0, 0};
    t_ = t;
    detected_t_ = t;
    detected_size_ = box.size();
    bridge_.remember(image, box);
    history_.clear();
    history_.push(centre(box));
    particles_.assign(static_cast<std::size_t>(p_.first_pass_particles), box);
    appearance_ = 1.0;
    passes_ = 0;
    occlusion_ = false;
  }

  std::optional<TargetEstimate> step(const cv::Mat& image, double t, bool occlusion) override {
    const double dt = t > t_ ? t - t_ : kDefaultDt;
    last_centre_ = centre(box_);
    last_velocity_ = velocity_;
    last_dt_ = dt;
    velocity_measured_ = false;
    occlusion_ = occlusion;
    const double alpha = occlusion_ ? p_.occlusion_alpha : p_.alpha;
    const cv::Point2f shift = p_.constant_velocity ? velocity_ * static_cast<float>(dt) : cv::Point2f(0, 0);
    const cv::Rect2f predicted(box_.x + shift.x, box_.y + shift.y, box_.width, box_.height);
    const CueMaps maps = compute_cue_maps(image, cue_roi(predicted, p_.cues.roi_scale, image.size()),
                                          colour_model_, p_.cues);

    // First pass: last frame's selected particles, moved by the dynamic model and jittered.
    std::vector<cv::Rect2f> boxes;
    boxes.reserve(static_cast<std::size_t>(p_.first_pass_particles));
    boxes.push_back(predicted);
    for (int j = 1; j < p_.first_pass_particles; ++j) {
      const cv::Rect2f& s = particles_[static_cast<std::size_t>(j) % particles_.size()];
      boxes.push_back(jitter({s.x + shift.x, s.y + shift.y, s.width, s.height}, 1.0));
    }
    std::vector<Scored> scored = weigh(boxes, maps, alpha);
    std::vector<cv::Rect2f> kept = select(scored, p_.first_pass_particles);
    Scored best = heaviest(scored);
    cv::Rect2f estimate = estimate_of(scored, best);
    passes_ = 1;

    // Local passes: fewer particles, tighter spread, around what the last pass kept.
    double spread = 1.0;
    for (int pass = 0; pass < p_.max_local_passes; ++pass) {
      spread *= p_.local_shrink;
      boxes.clear();
      boxes.push_back(estimate);
      for (int j = 1; j < p_.local_pass_particles; ++j)
        boxes.push_back(jitter(kept[static_cast<std::size_t>(j) % kept.size()], spread));
      scored = weigh(boxes, maps, alpha);
      kept = select(scored, p_.local_pass_particles);
      const Scored pass_best = heaviest(scored);
      if (pass_best.weight > best.weight) best = pass_best;
      const cv::Rect2f next = estimate_of(scored, best);
      ++passes_;
      const cv::Point2f moved = centre(next) - centre(estimate);
      estimate = next;
      if (std::hypot(moved.x, moved.y) < p_.settle_px) break;
    }

    if (occlusion) {
      bridge_.forget();
    } else if (bridge_allowed_ && t > detected_t_) {
      // The filter takes its first sample on the first silent frame, where the face is still
      // about where it was detected; it corrects only from bridge_after_s on.
      bridge(image, estimate, kept, t - detected_t_ > p_.bridge_after_s);
    }

    const Scored at_estimate = weigh({estimate}, maps, alpha).front();
    appearance_ = at_estimate.appearance;
    // Only the face model says the face is seen: a bridge that followed something else (the
    // face in front, the background) must not keep a track alive as a false report.
    const bool visible = appearance_ >= p_.visible_similarity;
    if (occlusion && !visible) {
      // A face hidden behind another: its particles would settle on the face in front (same
      // colour, same edges) and take its identity along. Coast on the damped velocity instead.
      velocity_ *= static_cast<float>(p_.coast_damping);
      estimate = predicted;
    } else if (occlusion_) {
      // Occlusion mode leans on motion, and Eq. (28) rewards a candidate the farther it runs
      // ahead of the past centres: left alone, estimate and velocity feed each other and the
      // box runs away. So the velocity is held (damped) and the estimate may stray from the
      // constant-velocity prediction by at most `occlusion_max_step` widths per frame.
      velocity_ *= static_cast<float>(p_.coast_damping);
      const cv::Point2f off = centre(estimate) - centre(predicted);
      const double len = std::hypot(off.x, off.y);
      const double cap = p_.occlusion_max_step * predicted.width;
      if (len > cap) estimate = at(centre(predicted) + off * static_cast<float>(cap / len), estimate.width, estimate.height);
    } else {
      measure_velocity(centre(estimate));
    }
    if (visible && !occlusion_) {
      blend_signature(model_, sample_signature(maps, estimate, p_.cues), p_.model_adapt);
    }
    particles_ = std::move(kept);
    box_ = estimate;
    history_.push(centre(estimate));
    t_ = t;
    return TargetEstimate{estimate, appearance_, visible};
  }

  void allow_bridge(bool allowed) override {
    bridge_allowed_ = allowed;
    if (!allowed) bridge_.forget();
  }

  void correct(const cv::Mat& image, const cv::Rect2f& box, double t) override {
    const auto g = static_cast<float>(p_.detection_gain);
    const auto gs = static_cast<float>(p_.detection_size_gain);
    const cv::Point2f c = centre(box_) + (centre(box) - centre(box_)) * g;
    const cv::Rect2f corrected =
        at(c, box_.width + (box.width - box_.width) * gs, box_.height + (box.height - box_.height) * gs);
    const cv::Point2f delta = centre(corrected) - centre(box_);
    for (auto& s : particles_) {
      s.x += delta.x;
      s.y += delta.y;
    }
    colour_model_ = learn_colour_model(image, box, colour_, &colour_model_, p_.detection_adapt);
    const CueMaps maps = compute_cue_maps(image, cue_roi(box, 1.3, image.size()), colour_model_, p_.cues);
    blend_signature(model_, sample_signature(maps, box, p_.cues), p_.detection_adapt);
    box_ = corrected;
    detected_t_ = t;
    detected_size_ = corrected.size();
    bridge_.remember(image, corrected);
    // The velocity is that of the face, so it is measured on the corrected position: measured
    // on the filter's own estimate it would learn the filter's bias between two corrections.
    if (velocity_measured_) measure_velocity(centre(corrected));
    t_ = t;
  }

  double appearance_at(const cv::Mat& image, const cv::Rect2f& box) const override {
    const CueMaps maps = compute_cue_maps(image, cue_roi(box, 1.3, image.size()), colour_model_, p_.cues);
    const Signature s = sample_signature(maps, box, p_.cues);
    return appearance(bhattacharyya(model_.colour, s.colour), bhattacharyya(model_.edge, s.edge));
  }

  TargetSnapshot snapshot() const override {
    TargetSnapshot s;
    s.box = box_;
    s.velocity = velocity_;
    s.appearance = appearance_;
    s.passes = passes_;
    s.occlusion_mode = occlusion_;
    for (const auto& b : particles_) s.particles.push_back({b, 1.0 / double(particles_.size())});
    return s;
  }

 private:
  // Colour and edge only, with the normal weights: beta Mc + alpha Me (beta = 1 - alpha).
  [[nodiscard]] double appearance(double mc, double me) const {
    return (1.0 - p_.alpha) * mc + p_.alpha * me;
  }

  // Detector silence: steps the bridge on this frame and, with `pull`, pulls `estimate` onto its
  // box and back to the last detected size (the particles' scale jitter would random-walk it),
  // and moves the kept particles along (same shift, same size) so the next frame's search
  // starts there. Nothing is touched when the bridge is off or has lost the face.
  void bridge(const cv::Mat& image, cv::Rect2f& estimate, std::vector<cv::Rect2f>& kept, bool pull) {
    if (p_.bridge_gain <= 0.0) return;
    const std::optional<cv::Rect2f> found = bridge_.follow(image);
    if (!found || !pull) return;
    const cv::Point2f delta = (centre(*found) - centre(estimate)) * static_cast<float>(p_.bridge_gain);
    estimate = at(centre(estimate) + delta, detected_size_.width, detected_size_.height);
    for (auto& k : kept) k = at(centre(k) + delta, detected_size_.width, detected_size_.height);
  }

  // velocity_ = smoothed (centre - last frame's centre) / dt, from this frame's start state.
  void measure_velocity(cv::Point2f now) {
    const cv::Point2f inst = (now - last_centre_) * static_cast<float>(1.0 / last_dt_);
    velocity_ = last_velocity_ * static_cast<float>(p_.velocity_smoothing) +
                inst * static_cast<float>(1.0 - p_.velocity_smoothing);
    velocity_measured_ = true;
  }

  [[nodiscard]] cv::Rect2f jitter(const cv::Rect2f& s, double spread) {
    std::normal_distribution<double> n(0.0, 1.0);
    const double pos = p_.position_noise * spread * s.width;
    const double scale = std::exp(p_.scale_noise * spread * n(rng_));
    const cv::Point2f c = centre(s) + cv::Point2f(static_cast<float>(pos * n(rng_)), static_cast<float>(pos * n(rng_)));
    return at(c, static_cast<float>(s.width * scale), static_cast<float>(s.height * scale));
  }

  [[nodiscard]] std::vector<Scored> weigh(const std::vector<cv::Rect2f>& boxes, const CueMaps& maps,
                                          double alpha) const {
    std::vector<Scored> out;
    out.reserve(boxes.size());
    const double norm = 1.0 / (std::sqrt(2.0 * std::numbers::pi) * p_.sigma);
    for (const auto& b : boxes) {
      const Signature s = sample_signature(maps, b, p_.cues);
      const double mc = bhattacharyya(model_.colour, s.colour);
      const double me = bhattacharyya(model_.edge, s.edge);
      const cv::Point2f c = centre(b);
      // In occlusion mode the motion cue carries most of the weight and the history is the
      // filter's own estimates, so the paper's bin edges would steer the face behind sideways
      // (cues.hpp, OrientationVote); outside it the face model leads and the paper's vote stays.
      const double mv = motion_cue(history_, {c.x, c.y}, occlusion_ ? OrientationVote::centred : OrientationVote::bins);
      const double m = combine_cues(mc, me, mv, alpha);
      const double dis2 = std::max(0.0, 1.0 - m);  // Dis^2 with Dis = sqrt(1 - M)
      out.push_back({b, m, appearance(mc, me), norm * std::exp(-dis2 / (2.0 * p_.sigma * p_.sigma))});
    }
    return out;
  }

  // Selection: particles at or above the threshold become copies in proportion to their weight
  // (so the copies are even-weighted); the rest are dropped.
  [[nodiscard]] std::vector<cv::Rect2f> select(const std::vector<Scored>& scored, int n) const {
    const double top = heaviest(scored).weight;
    double mass = 0.0;
    for (const auto& s : scored)
      if (s.weight >= p_.selection_threshold * top) mass += s.weight;
    std::vector<cv::Rect2f> out;
    out.reserve(static_cast<std::size_t>(n));
    for (const auto& s : scored) {
      if (s.weight < p_.selection_threshold * top || mass <= 0.0) continue;
      const long copies = std::lround(n * s.weight / mass);
      for (long k = 0; k < copies && static_cast<int>(out.size()) < n; ++k) out.push_back(s.box);
    }
    while (static_cast<int>(out.size()) < n) out.push_back(heaviest(scored).box);
    return out;
  }

  [[nodiscard]] static Scored heaviest(const std::vector<Scored>& scored) {
    return *std::max_element(scored.begin(), scored.end(),
                             [](const Scored& a, const Scored& b) { return a.weight < b.weight; });
  }

  [[nodiscard]] cv::Rect2f estimate_of(const std::vector<Scored>& scored, const Scored& best) const {
    if (p_.estimator == Estimator::heaviest) return best.box;
    const double top = heaviest(scored).weight;
    double sw = 0, x = 0, y = 0, w = 0, h = 0;
    for (const auto& s : scored) {
      if (s.weight < p_.selection_threshold * top) continue;
      const cv::Point2f c = centre(s.box);
      sw += s.weight;
      x += s.weight * c.x;
      y += s.weight * c.y;
      w += s.weight * s.box.width;
      h += s.weight * s.box.height;
    }
    if (sw <= 0.0) return best.box;
    return at({static_cast<float>(x / sw), static_cast<float>(y / sw)}, static_cast<float>(w / sw),
              static_cast<float>(h / sw));
  }

  ParticleFilterParams p_;
  CentreHistory history_;
  std::mt19937_64 rng_;
  bool colour_ = false;
  FaceColourModel colour_model_;
  Signature model_;
  cv::Rect2f box_;
  cv::Point2f velocity_;
  cv::Point2f last_centre_;      // at the start of the current frame
  cv::Point2f last_velocity_;    // at the start of the current frame
  double last_dt_ = kDefaultDt;
  bool velocity_measured_ = false;  // this frame's velocity came from a measured position
  double t_ = 0.0;
  double detected_t_ = 0.0;      // of the last detection (or reset)
  cv::Size2f detected_size_;     // the box size after the last detection
  SilenceBridge bridge_;
  std::vector<cv::Rect2f> particles_;
  double appearance_ = 0.0;
  int passes_ = 0;
  bool occlusion_ = false;
  bool bridge_allowed_ = true;
};

}  // namespace

std::unique_ptr<TargetTracker> make_particle_filter(const ParticleFilterParams& params, std::uint64_t seed) {
  return std::make_unique<ParticleFilter>(params, seed);
}

}  // namespace minder::core::track
