#include <minder/core/track/appearance.hpp>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

namespace minder::core::track {
namespace {

constexpr int kHueBins = 16;
constexpr int kSatBins = 8;
constexpr int kQuadrants = 4;

cv::Mat hsv_roi(const cv::Mat& image, const cv::Rect& roi) {
  cv::Mat hsv;
  cv::cvtColor(image(roi), hsv, cv::COLOR_BGR2HSV);
  return hsv;
}

cv::Mat ellipse_mask(const cv::Size& size, const cv::Rect2f& box_in_roi) {
  cv::Mat mask(size, CV_8U, cv::Scalar(0));
  const cv::Point2f c(box_in_roi.x + box_in_roi.width / 2, box_in_roi.y + box_in_roi.height / 2);
  // The inner 80 % of the ellipse: the face's skin, not the hair or background at its rim.
  cv::ellipse(mask, cv::RotatedRect(c, {box_in_roi.width * 0.8f, box_in_roi.height * 0.8f}, 0),
              cv::Scalar(255), cv::FILLED);
  return mask;
}

void normalise(std::vector<float>& h) {
  const double s = std::accumulate(h.begin(), h.end(), 0.0);
  if (s <= 0.0) return;
  for (auto& v : h) v = static_cast<float>(v / s);
}

}  // namespace

cv::Rect cue_roi(const cv::Rect2f& box, double scale, const cv::Size& image) {
  const double w = box.width * scale;
  const double h = box.height * scale;
  const double cx = box.x + box.width / 2.0;
  const double cy = box.y + box.height / 2.0;
  const cv::Rect r(static_cast<int>(std::floor(cx - w / 2)), static_cast<int>(std::floor(cy - h / 2)),
                   static_cast<int>(std::ceil(w)), static_cast<int>(std::ceil(h)));
  return r & cv::Rect(0, 0, image.width, image.height);
}

cv::Mat grey_roi(const cv::Mat& image, const cv::Rect& roi) {
  if (image.channels() == 1) return image(roi);
  cv::Mat grey;
  cv::cvtColor(image(roi), grey, cv::COLOR_BGR2GRAY);
  return grey;
}

FaceColourModel learn_colour_model(const cv::Mat& image, const cv::Rect2f& box, bool colour,
                                   const FaceColourModel* previous, double rate) {
  FaceColourModel m;
  m.colour = colour && image.channels() == 3;
  if (!m.colour) return m;
  const cv::Rect roi = cv::Rect(box) & cv::Rect(0, 0, image.cols, image.rows);
  if (roi.area() <= 0) return previous ? *previous : m;
  const cv::Mat hsv = hsv_roi(image, roi);
  cv::Mat mask = ellipse_mask(roi.size(), cv::Rect2f(box.x - roi.x, box.y - roi.y, box.width, box.height));
  cv::Mat bright;
  cv::inRange(hsv, cv::Scalar(0, 0, 20), cv::Scalar(180, 255, 255), bright);
  mask &= bright;
  const int channels[] = {0, 1};
  const int sizes[] = {kHueBins, kSatBins};
  const float hue[] = {0, 180};
  const float sat[] = {0, 256};
  const float* ranges[] = {hue, sat};
  cv::calcHist(&hsv, 1, channels, mask, m.hs_hist, 2, sizes, ranges);
  cv::normalize(m.hs_hist, m.hs_hist, 0, 255, cv::NORM_MINMAX);
  if (previous && previous->colour && !previous->hs_hist.empty() && rate < 1.0) {
    m.hs_hist = previous->hs_hist * (1.0 - rate) + m.hs_hist * rate;
    cv::normalize(m.hs_hist, m.hs_hist, 0, 255, cv::NORM_MINMAX);
  }
  return m;
}

CueMaps compute_cue_maps(const cv::Mat& image, const cv::Rect& roi, const FaceColourModel& model,
                         const CueParams& params) {
  CueMaps maps;
  maps.roi = roi;
  if (roi.area() <= 0) return maps;
  const cv::Mat grey = grey_roi(image, roi);
  if (model.colour && image.channels() == 3 && !model.hs_hist.empty()) {
    const cv::Mat hsv = hsv_roi(image, roi);
    const int channels[] = {0, 1};
    const float hue[] = {0, 180};
    const float sat[] = {0, 256};
    const float* ranges[] = {hue, sat};
    cv::calcBackProject(&hsv, 1, channels, model.hs_hist, maps.level, ranges);
  } else {
    maps.level = grey.clone();
  }
  cv::Mat dx, dy;
  cv::Sobel(grey, dx, CV_32F, 1, 0, 3);
  cv::Sobel(grey, dy, CV_32F, 0, 1, 3);
  cv::Mat angle;
  cv::cartToPolar(dx, dy, maps.edge_mag, angle, true);
  maps.edge_bin.create(roi.size(), CV_8U);
  const float per_bin = 360.f / static_cast<float>(params.edge_bins);
  for (int y = 0; y < roi.height; ++y) {
    const float* a = angle.ptr<float>(y);
    auto* b = maps.edge_bin.ptr<std::uint8_t>(y);
    for (int x = 0; x < roi.width; ++x)
      b[x] = static_cast<std::uint8_t>(std::min(params.edge_bins - 1, static_cast<int>(a[x] / per_bin)));
  }
  return maps;
}

Signature sample_signature(const CueMaps& maps, const cv::Rect2f& box, const CueParams& params) {
  Signature s;
  s.colour.assign(static_cast<std::size_t>(kQuadrants * params.level_bins), 0.f);
  s.edge.assign(static_cast<std::size_t>(kQuadrants * params.edge_bins), 0.f);
  if (maps.level.empty()) return s;
  const float cx = box.x + box.width / 2 - static_cast<float>(maps.roi.x);
  const float cy = box.y + box.height / 2 - static_cast<float>(maps.roi.y);
  const int level_shift = 256 / params.level_bins;
  const int g = params.grid;
  for (int j = 0; j < g; ++j) {
    const float v = (static_cast<float>(j) + 0.5f) / static_cast<float>(g) * 2.f - 1.f;
    const int py = static_cast<int>(cy + v * box.height / 2);
    if (py < 0 || py >= maps.level.rows) continue;
    const auto* level = maps.level.ptr<std::uint8_t>(py);
    const auto* ebin = maps.edge_bin.ptr<std::uint8_t>(py);
    const auto* emag = maps.edge_mag.ptr<float>(py);
    for (int i = 0; i < g; ++i) {
      const float u = (static_cast<float>(i) + 0.5f) / static_cast<float>(g) * 2.f - 1.f;
      const float r2 = u * u + v * v;
      if (r2 > 1.f) continue;
      const int px = static_cast<int>(cx + u * box.width / 2);
      if (px < 0 || px >= maps.level.cols) continue;
      const float k = 1.f - r2;  // Epanechnikov: the rim, where background leaks in, counts least
      const int quadrant = (u >= 0.f ? 1 : 0) + (v >= 0.f ? 2 : 0);
      s.colour[static_cast<std::size_t>(quadrant * params.level_bins + level[px] / level_shift)] += k;
      s.edge[static_cast<std::size_t>(quadrant * params.edge_bins + ebin[px])] += k * emag[px];
    }
  }
  normalise(s.colour);
  normalise(s.edge);
  return s;
}

void blend_signature(Signature& model, const Signature& observed, double rate) {
  auto blend = [rate](std::vector<float>& a, const std::vector<float>& b) {
    if (a.size() != b.size()) {
      a = b;
      return;
    }
    normalise(a);
    for (std::size_t k = 0; k < a.size(); ++k)
      a[k] = static_cast<float>((1.0 - rate) * a[k] + rate * b[k]);
    normalise(a);
  };
  blend(model.colour, observed.colour);
  blend(model.edge, observed.edge);
}

}  // namespace minder::core::track
