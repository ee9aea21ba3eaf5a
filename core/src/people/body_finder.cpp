#include <minder/core/people/body_finder.hpp>

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include <minder/core/people/camera_bearing.hpp>

namespace minder::core::people {
namespace {

struct Window {
  cv::Rect2f box;
  double score = 0.0;
};

double iou(const cv::Rect2f& a, const cv::Rect2f& b) {
  const float inter = (a & b).area();
  return inter > 0 ? inter / (a.area() + b.area() - inter) : 0.0;
}

// Swain and Ballard's ratio histogram: a model colour that fills much of the image (the wall
// behind everyone) says little about where the person is, so its weight is the model's share
// over the image's, at most 1.
std::vector<float> ratio_weights(const std::vector<float>& model, const std::vector<float>& image) {
  std::vector<float> w(model.size(), 0.0f);
  for (std::size_t b = 0; b < model.size(); ++b) w[b] = image[b] > 0 ? std::min(model[b] / image[b], 1.0f) : 0.0f;
  return w;
}

// The integral image of one stripe's back-projection.
cv::Mat1d back_projection_integral(const BinnedImage& image, const std::vector<float>& weights) {
  cv::Mat1f bp(image.bins.size());
  for (int y = 0; y < bp.rows; ++y) {
    const auto* bin = image.bins.ptr<std::uint16_t>(y);
    auto* out = bp.ptr<float>(y);
    for (int x = 0; x < bp.cols; ++x) out[x] = weights[bin[x]];
  }
  cv::Mat1d sum;
  cv::integral(bp, sum, CV_64F);
  return sum;
}

double mean_in(const cv::Mat1d& sum, const cv::Rect& r) {
  return (sum(r.y + r.height, r.x + r.width) - sum(r.y, r.x + r.width) - sum(r.y + r.height, r.x) + sum(r.y, r.x)) /
         r.area();
}

// Back-projection score of one window: the mean over the stripes the model has that are at
// least half inside the image; nullopt when none is.
std::optional<double> window_score(const std::vector<cv::Mat1d>& sums, const cv::Rect2f& box, const cv::Rect& bounds) {
  const float band = box.height / static_cast<float>(sums.size());
  double total = 0.0;
  int counted = 0;
  for (std::size_t k = 0; k < sums.size(); ++k) {
    if (sums[k].empty()) continue;
    const cv::Rect stripe(cv::Point(cvRound(box.x), cvRound(box.y + band * static_cast<float>(k))),
                          cv::Point(cvRound(box.x + box.width), cvRound(box.y + band * static_cast<float>(k + 1))));
    const cv::Rect inside = stripe & bounds;
    if (stripe.area() <= 0 || inside.area() * 2 < stripe.area()) continue;
    total += mean_in(sums[k], inside);
    ++counted;
  }
  if (!counted) return std::nullopt;
  return total / counted;
}

}  // namespace

std::vector<BodySighting> find_bodies(const BinnedImage& image, const BodyAppearance& model, const CameraView& camera,
                                      const BodySearchParams& search, const AppearanceParams& appearance,
                                      const TorsoGeometry& geometry) {
  if (!model.seen() || image.bins.empty()) return {};
  const cv::Rect bounds(0, 0, image.bins.cols, image.bins.rows);
  std::vector<float> whole(static_cast<std::size_t>(image.bin_count), 0.0f);
  for (int y = 0; y < image.bins.rows; ++y) {
    const auto* bin = image.bins.ptr<std::uint16_t>(y);
    for (int x = 0; x < image.bins.cols; ++x) whole[bin[x]] += 1.0f;
  }
  for (auto& v : whole) v /= static_cast<float>(bounds.area());
  std::vector<cv::Mat1d> sums(model.stripes.size());
  for (std::size_t k = 0; k < model.stripes.size(); ++k)
    if (model.stripes[k].size() == whole.size())
      sums[k] = back_projection_integral(image, ratio_weights(model.stripes[k], whole));

  std::vector<Window> windows;
  for (double face = search.min_face_px; face <= search.max_face_px * 1.0001; face *= search.scale_step) {
    const auto w = static_cast<float>(face * geometry.width_faces), h = static_cast<float>(face * geometry.height_faces);
    const float dx = std::max(1.0f, static_cast<float>(search.stride) * w);
    const float dy = std::max(1.0f, static_cast<float>(search.stride) * h);
    const float out_x = static_cast<float>(1.0 - search.min_inside) * w, out_y = static_cast<float>(1.0 - search.min_inside) * h;
    for (float y = -out_y; y + h <= static_cast<float>(bounds.height) + out_y; y += dy)
      for (float x = -out_x; x + w <= static_cast<float>(bounds.width) + out_x; x += dx) {
        const cv::Rect2f box(x, y, w, h);
        if ((box & cv::Rect2f(bounds)).area() < search.min_inside * box.area()) continue;
        if (const auto s = window_score(sums, box, bounds)) windows.push_back({box, *s});
      }
  }
  std::sort(windows.begin(), windows.end(), [](const Window& a, const Window& b) { return a.score > b.score; });

  std::vector<BodySighting> found;
  std::vector<cv::Rect2f> tried;
  for (const auto& win : windows) {
    if (static_cast<int>(tried.size()) >= search.verified) break;
    if (std::any_of(tried.begin(), tried.end(), [&](const cv::Rect2f& t) { return iou(t, win.box) > search.overlap; }))
      continue;
    tried.push_back(win.box);
    const double s = similarity(describe(image, win.box, appearance), model);
    if (s < search.min_similarity) continue;
    found.push_back({win.box, s, camera_bearing_deg(win.box.x + win.box.width / 2, camera.width, camera.hfov_deg, camera.pan_deg)});
  }
  std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) { return a.similarity > b.similarity; });
  // Windows of different scales on one person both pass: the most similar keeps the place.
  const auto centre = [](const cv::Rect2f& r) { return cv::Point2f(r.x + r.width / 2, r.y + r.height / 2); };
  std::vector<BodySighting> out;
  for (const auto& f : found)
    if (std::none_of(out.begin(), out.end(), [&](const BodySighting& o) {
          return o.box.contains(centre(f.box)) || f.box.contains(centre(o.box));
        }))
      out.push_back(f);
  return out;
}

}  // namespace minder::core::people
