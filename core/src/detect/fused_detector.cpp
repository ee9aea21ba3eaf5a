#include "fused_detector.hpp"

#include <minder/core/detect/grouping.hpp>
#include <minder/core/detect/skin_rules.hpp>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <stdexcept>

namespace minder::core::detail {

namespace {
// A verifier hit must overlap its proposal this much to confirm it (the proposer's boxes are
// looser than dlib's tight ones, so a modest overlap is the right test).
constexpr float kConfirmIou = 0.3f;
constexpr float kDuplicateIou = 0.4f;
// The UV nonlinear region reaches down to grey (U = V = 0), so walls and shadows pass it; for
// choosing where to search, skin must also be measurably red (V above this).
constexpr double kWindowMinV = 4.0;

bool is_window_skin(const cv::Vec3b& px) {
  const Yuv c = bgr_to_yuv(px[0], px[1], px[2]);
  return c.v > kWindowMinV && skin_uv_nonlinear(c.u, c.v);
}
}  // namespace

FusedDetector::FusedDetector(const FusedParams& params) : params_(params), proposer_(params.cascade) {
  if (params.scale_factor <= 1.0) throw std::invalid_argument("fused.scale_factor must be > 1");
  if (params.verify_size < 80) throw std::invalid_argument("fused.verify_size must be >= 80");
  if (params.min_skin_share < 0.0 || params.min_skin_share > 1.0)
    throw std::invalid_argument("fused.min_skin_share must be in [0, 1]");
}

double FusedDetector::skin_share(const cv::Mat& bgr, const cv::Rect2f& box) const {
  // The central half of the box: cheeks, nose and mouth, not hair or background.
  const cv::Rect centre = cv::Rect(cv::Rect2f(box.x + box.width * 0.25f, box.y + box.height * 0.25f,
                                              box.width * 0.5f, box.height * 0.5f)) &
                          cv::Rect(0, 0, bgr.cols, bgr.rows);
  if (centre.area() == 0) return 0.0;
  int skin = 0;
  for (int y = centre.y; y < centre.y + centre.height; ++y) {
    const auto* px = bgr.ptr<cv::Vec3b>(y);
    for (int x = centre.x; x < centre.x + centre.width; ++x)
      skin += is_skin(SkinRule::uv_nonlinear, px[x][0], px[x][1], px[x][2]) ? 1 : 0;
  }
  return static_cast<double>(skin) / centre.area();
}

std::optional<Detection> FusedDetector::verify(const cv::Mat& grey, const cv::Rect2f& box) {
  const float pad = static_cast<float>(params_.verify_margin) * box.width;
  const cv::Rect crop = cv::Rect(cv::Rect2f(box.x - pad, box.y - pad, box.width + 2 * pad,
                                            box.height + 2 * pad)) &
                        cv::Rect(0, 0, grey.cols, grey.rows);
  if (crop.area() == 0) return std::nullopt;
  const double scale = params_.verify_size / static_cast<double>(box.width);
  cv::Mat patch;
  cv::resize(grey(crop), patch, {}, scale, scale, scale < 1.0 ? cv::INTER_AREA : cv::INTER_LINEAR);
  const auto hits = verifier_.scan(patch, 0, params_.verify_min_score);
  const cv::Rect2f local((box.x - crop.x) * static_cast<float>(scale),
                         (box.y - crop.y) * static_cast<float>(scale),
                         box.width * static_cast<float>(scale), box.height * static_cast<float>(scale));
  std::optional<Detection> best;
  for (const Detection& h : hits) {
    if (iou(h.box, local) < kConfirmIou || (best && best->score >= h.score)) continue;
    best = h;
  }
  if (!best) return std::nullopt;
  const float inv = static_cast<float>(1.0 / scale);
  return Detection{cv::Rect2f(best->box.x * inv + static_cast<float>(crop.x),
                              best->box.y * inv + static_cast<float>(crop.y), best->box.width * inv,
                              best->box.height * inv),
                   margin_to_score(best->score)};
}

std::vector<cv::Rect> FusedDetector::skin_windows(const cv::Mat& bgr, int min_face) const {
  // Classified at half resolution: a face of min_face pixels is still min_face / 2 wide there,
  // and the cost is a quarter.
  cv::Mat half;
  cv::pyrDown(bgr, half);
  cv::Mat mask(half.size(), CV_8UC1);
  for (int y = 0; y < half.rows; ++y) {
    const auto* px = half.ptr<cv::Vec3b>(y);
    auto* out = mask.ptr<std::uint8_t>(y);
    for (int x = 0; x < half.cols; ++x) out[x] = is_window_skin(px[x]) ? 255 : 0;
  }
  cv::medianBlur(mask, mask, 3);  // isolated skin-coloured pixels are texture, not faces
  const int grow = std::max(1, min_face / 8);
  cv::dilate(mask, mask, cv::getStructuringElement(cv::MORPH_RECT, {2 * grow + 1, 2 * grow + 1}));
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  const cv::Rect frame(0, 0, bgr.cols, bgr.rows);
  // The smallest face covers (min_face / 2)^2 half-resolution pixels, at least a quarter skin.
  const double min_area = 0.25 * (min_face / 2.0) * (min_face / 2.0);
  std::vector<cv::Rect> windows;
  for (int i = 1; i < n; ++i) {
    if (stats.at<int>(i, cv::CC_STAT_AREA) < min_area) continue;
    const cv::Rect r(2 * stats.at<int>(i, cv::CC_STAT_LEFT), 2 * stats.at<int>(i, cv::CC_STAT_TOP),
                     2 * stats.at<int>(i, cv::CC_STAT_WIDTH), 2 * stats.at<int>(i, cv::CC_STAT_HEIGHT));
    // A face is wider than its skin (hair, the cascade's own margin): pad by half a face.
    const int pad = std::max(min_face / 2, std::max(r.width, r.height) / 4);
    windows.push_back(cv::Rect(r.x - pad, r.y - pad, r.width + 2 * pad, r.height + 2 * pad) & frame);
  }
  // Overlapping windows merge, so a face is scanned once and never cut by a window edge.
  for (bool merged = true; merged;) {
    merged = false;
    for (std::size_t i = 0; i < windows.size() && !merged; ++i)
      for (std::size_t j = i + 1; j < windows.size() && !merged; ++j)
        if ((windows[i] & windows[j]).area() > 0) {
          windows[i] |= windows[j];
          windows.erase(windows.begin() + static_cast<std::ptrdiff_t>(j));
          merged = true;
        }
  }
  return windows;
}

std::vector<Detection> FusedDetector::detect_roi(const cv::Mat& image, const cv::Rect& roi) {
  const cv::Mat grey = to_grey(image);
  const auto [lo, hi] = face_size_limits(image.size(), params_.min_size, params_.min_size_fraction,
                                         params_.max_size_fraction);
  const bool colour = image.type() == CV_8UC3 && has_colour(image(roi));
  // Colour frames: scan only around skin. Grey frames: colour says nothing, scan everything.
  std::vector<cv::Rect> windows{roi};
  if (colour) {
    windows = skin_windows(image(roi), lo);
    for (cv::Rect& w : windows) w += roi.tl();
  }
  std::vector<Detection> confirmed;
  for (const cv::Rect& w : windows) {
    if (w.width < lo || w.height < lo) continue;
    cv::Mat equalised;
    cv::equalizeHist(grey(w), equalised);
    const int max_face = std::min({hi, w.width, w.height});
    const ScanParams scan{HaarGrouping::opencv, params_.scale_factor, params_.min_neighbors, 0.0, lo, max_face};
    for (Detection p : proposer_.scan(equalised, scan)) {
      p.box += cv::Point2f(w.tl());
      if (colour && skin_share(image, p.box) < params_.min_skin_share) continue;
      if (auto v = verify(grey, p.box)) confirmed.push_back(*v);
    }
  }
  return suppress_overlaps(std::move(confirmed), kDuplicateIou);
}

}  // namespace minder::core::detail
