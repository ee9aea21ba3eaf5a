#include <minder/core/people/body_appearance.hpp>

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace minder::core::people {
namespace {

int chromatic_bins(const AppearanceParams& p) { return p.hue_bins * p.saturation_bins; }

// Hue bins are coarse, so a colour near a bin edge would jump between bins with a little noise;
// spreading each hue bin over its neighbours (the hue circle wraps) keeps such colours alike.
void spread_hue(std::vector<float>& h, const AppearanceParams& p) {
  const std::vector<float> raw(h.begin(), h.begin() + chromatic_bins(p));
  for (int hb = 0; hb < p.hue_bins; ++hb)
    for (int sb = 0; sb < p.saturation_bins; ++sb) {
      const int prev = (hb + p.hue_bins - 1) % p.hue_bins, next = (hb + 1) % p.hue_bins;
      h[hb * p.saturation_bins + sb] = 0.5f * raw[hb * p.saturation_bins + sb] +
                                       0.25f * (raw[prev * p.saturation_bins + sb] + raw[next * p.saturation_bins + sb]);
    }
}

}  // namespace

cv::Rect2f torso_box(const cv::Rect2f& face, const TorsoGeometry& g) {
  const float w = face.width * static_cast<float>(g.width_faces), h = face.height * static_cast<float>(g.height_faces);
  return {face.x + face.width / 2 - w / 2, face.y + face.height * (1.0f + static_cast<float>(g.gap_faces)), w, h};
}

cv::Rect2f face_above(const cv::Rect2f& torso, const TorsoGeometry& g) {
  const float w = torso.width / static_cast<float>(g.width_faces), h = torso.height / static_cast<float>(g.height_faces);
  return {torso.x + torso.width / 2 - w / 2, torso.y - h * (1.0f + static_cast<float>(g.gap_faces)), w, h};
}

BinnedImage bin_colours(const cv::Mat& bgr, const AppearanceParams& p) {
  CV_Assert(bgr.type() == CV_8UC3);
  cv::Mat hsv;
  cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV);
  BinnedImage out{cv::Mat1w(bgr.size()), chromatic_bins(p) + p.value_bins};
  const int s_span = 256 - p.min_saturation;
  for (int y = 0; y < hsv.rows; ++y) {
    const auto* px = hsv.ptr<cv::Vec3b>(y);
    auto* bin = out.bins.ptr<std::uint16_t>(y);
    for (int x = 0; x < hsv.cols; ++x) {
      const int h = px[x][0], s = px[x][1], v = px[x][2];
      if (s >= p.min_saturation && v >= p.min_value)
        bin[x] = static_cast<std::uint16_t>(std::min(h * p.hue_bins / 180, p.hue_bins - 1) * p.saturation_bins +
                                            (s - p.min_saturation) * p.saturation_bins / s_span);
      else
        bin[x] = static_cast<std::uint16_t>(chromatic_bins(p) + v * p.value_bins / 256);
    }
  }
  return out;
}

bool BodyAppearance::seen() const {
  return std::any_of(stripes.begin(), stripes.end(), [](const auto& s) { return !s.empty(); });
}

BodyAppearance describe(const BinnedImage& image, const cv::Rect2f& box, const AppearanceParams& p) {
  BodyAppearance out;
  out.stripes.resize(static_cast<std::size_t>(p.stripes));
  const cv::Rect bounds(0, 0, image.bins.cols, image.bins.rows);
  const float band = box.height / static_cast<float>(p.stripes);
  for (int k = 0; k < p.stripes; ++k) {
    const cv::Rect stripe(cv::Point(cvRound(box.x), cvRound(box.y + band * static_cast<float>(k))),
                          cv::Point(cvRound(box.x + box.width), cvRound(box.y + band * static_cast<float>(k + 1))));
    const cv::Rect inside = stripe & bounds;
    if (stripe.area() <= 0 || inside.area() * 2 < stripe.area()) continue;
    std::vector<float> h(static_cast<std::size_t>(image.bin_count), 0.0f);
    for (int y = inside.y; y < inside.y + inside.height; ++y) {
      const auto* bin = image.bins.ptr<std::uint16_t>(y);
      for (int x = inside.x; x < inside.x + inside.width; ++x) h[bin[x]] += 1.0f;
    }
    spread_hue(h, p);
    const float total = static_cast<float>(inside.area());
    for (auto& v : h) v /= total;
    out.stripes[static_cast<std::size_t>(k)] = std::move(h);
  }
  return out;
}

double similarity(const BodyAppearance& a, const BodyAppearance& b) {
  double sum = 0.0;
  int shared = 0;
  for (std::size_t k = 0; k < std::min(a.stripes.size(), b.stripes.size()); ++k) {
    const auto &ha = a.stripes[k], &hb = b.stripes[k];
    if (ha.empty() || hb.empty() || ha.size() != hb.size()) continue;
    double bc = 0.0;
    for (std::size_t i = 0; i < ha.size(); ++i) bc += std::sqrt(static_cast<double>(ha[i]) * hb[i]);
    sum += std::min(bc, 1.0);
    ++shared;
  }
  return shared ? sum / shared : 0.0;
}

std::optional<std::size_t> identify(const BodyAppearance& view, const std::vector<const BodyAppearance*>& people,
                                    const IdentifyParams& params) {
  std::optional<std::size_t> best;
  double best_s = 0.0, second = 0.0;
  for (std::size_t i = 0; i < people.size(); ++i) {
    const double s = similarity(view, *people[i]);
    if (!best || s > best_s) {
      if (best) second = best_s;
      best = i, best_s = s;
    } else {
      second = std::max(second, s);
    }
  }
  if (!best || best_s < params.min_similarity || best_s - second < params.margin) return std::nullopt;
  return best;
}

bool BodyModel::learn(const BodyAppearance& view) {
  if (!view.seen()) return false;
  if (samples_ == 0) {
    appearance_ = view;
    samples_ = 1;
    return true;
  }
  if (ready() && similarity(view, appearance_) < params_.min_agreement) {
    if (++disagreements_ < params_.relearn_after) return false;
    appearance_ = view;
    samples_ = 1;
    disagreements_ = 0;
    return true;
  }
  disagreements_ = 0;
  // The running mean of the first views, then an exponential forgetting at `rate`.
  const float w = static_cast<float>(std::max(params_.rate, 1.0 / (samples_ + 1)));
  appearance_.stripes.resize(std::max(appearance_.stripes.size(), view.stripes.size()));
  for (std::size_t k = 0; k < view.stripes.size(); ++k) {
    auto& m = appearance_.stripes[k];
    const auto& v = view.stripes[k];
    if (v.empty()) continue;
    if (m.size() != v.size()) {
      m = v;
      continue;
    }
    for (std::size_t i = 0; i < m.size(); ++i) m[i] = (1.0f - w) * m[i] + w * v[i];
  }
  ++samples_;
  return true;
}

}  // namespace minder::core::people
