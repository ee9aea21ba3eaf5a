#include "cascade_scanner.hpp"

#include "lbp_grid_scan.hpp"

#include <minder/core/detect/grouping.hpp>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

namespace minder::core::detail {

namespace {
// Coarse-to-fine: the whole cascade is tried on every corner of OpenCV's grid this many grid
// steps or fewer from a corner the coarse stages accept (on a level of scale >= 2 a step is a
// pixel, below 2 two pixels). 1 reaches every corner next to the coarse grid; 2 also the grid's
// next cells, where the coarse stages may have failed (1 loses faces that OpenCV's dense scan
// finds).
constexpr int kRefineSteps = 2;
}  // namespace

CascadeScanner::CascadeScanner(const std::string& path, int coarse_stages, int small_coarse_stages) {
  if (!std::filesystem::is_regular_file(path))
    throw std::invalid_argument("cascade file not found: " + path);
  if (!cascade_.load(path)) throw std::invalid_argument("not a readable cascade: " + path);
  if (coarse_stages < 0 || small_coarse_stages < 0) throw std::invalid_argument("coarse stages must be >= 0");
  if (coarse_stages == 0 && small_coarse_stages == 0) return;
  fine_.emplace(path);
  if (std::max(coarse_stages, small_coarse_stages) > fine_->stage_count())
    throw std::invalid_argument("coarse stages must be at most the cascade's " + std::to_string(fine_->stage_count()));
  coarse_stages_ = coarse_stages;
  small_coarse_stages_ = small_coarse_stages;
}

std::vector<Detection> CascadeScanner::scan(const cv::Mat& grey, const ScanParams& p) {
  const cv::Size min_size(p.min_size, p.min_size);
  const cv::Size max_size = p.max_size > 0 ? cv::Size(p.max_size, p.max_size) : cv::Size();
  std::vector<Detection> out;
  if (p.grouping == HaarGrouping::opencv) {
    std::vector<cv::Rect> faces;
    std::vector<int> neighbours;
    cascade_.detectMultiScale(grey, faces, neighbours, p.scale_factor, p.min_neighbors, 0,
                              min_size, max_size);
    const double k = std::max(1, p.min_neighbors);
    for (std::size_t i = 0; i < faces.size(); ++i)
      out.push_back({cv::Rect2f(faces[i]), static_cast<float>(neighbours[i] / (neighbours[i] + k))});
    return out;
  }
  return cluster_hits(raw_hits(grey, p), p.cluster_distance, p.min_neighbors);
}

std::vector<cv::Rect> CascadeScanner::raw_hits(const cv::Mat& grey, const ScanParams& p) {
  if (p.octaves) return octave_hits(grey, p);
  if (fine_) return coarse_fine_hits(grey, p);
  const cv::Size min_size(p.min_size, p.min_size);
  const cv::Size max_size = p.max_size > 0 ? cv::Size(p.max_size, p.max_size) : cv::Size();
  // min_neighbors = 0 switches OpenCV's grouping off and returns every accepted window.
  std::vector<cv::Rect> hits;
  cascade_.detectMultiScale(grey, hits, p.scale_factor, 0, 0, min_size, max_size);
  return hits;
}

std::vector<cv::Rect> CascadeScanner::octave_hits(const cv::Mat& grey, const ScanParams& p) {
  const cv::Size window = cascade_.getOriginalWindowSize();
  const int max_size = p.max_size > 0 ? std::min({p.max_size, grey.cols, grey.rows})
                                      : std::min(grey.cols, grey.rows);
  std::vector<cv::Rect> hits;
  cv::Mat octave = grey;  // `grey` halved `halvings` times
  int halvings = 0;
  // The levels OpenCV would scan (scale_factor^k, window sizes min..max), one call per level.
  for (double s = 1.0;; s *= p.scale_factor) {
    const int side = std::max(cvRound(window.width * s), cvRound(window.height * s));
    if (side > max_size) break;
    if (std::min(cvRound(window.width * s), cvRound(window.height * s)) < p.min_size) continue;
    while (s / (1 << halvings) >= 2.0) {
      cv::resize(octave, octave, {octave.cols / 2, octave.rows / 2}, 0, 0, cv::INTER_AREA);
      ++halvings;
    }
    const double f = s / (1 << halvings);  // in [1, 2): OpenCV steps 2 scaled pixels
    const cv::Size level(cvRound(window.width * f), cvRound(window.height * f));
    if (level.width > octave.cols || level.height > octave.rows) break;
    // detectMultiScale visits factors 1, step, step^2, ...: with min = max = this level's window
    // only the factor `f` is scanned (factor 1 itself when the window is unchanged).
    const double step = level == window ? 2.0 : f;
    std::vector<cv::Rect> found;
    cascade_.detectMultiScale(octave, found, step, 0, 0, level, level);
    const int k = 1 << halvings;
    for (const cv::Rect& r : found) hits.emplace_back(r.x * k, r.y * k, r.width * k, r.height * k);
  }
  return hits;
}

std::vector<cv::Point> CascadeScanner::level_corners(const cv::Mat& level, int grid, int stages) const {
  cv::Mat sum;
  cv::integral(level, sum, CV_32S);
  const LbpWindowClassifier::Bound cascade = fine_->bind(sum);
  const cv::Size window = fine_->window();
  if (stages == 0) return grid_hits(cascade, level.size(), window, grid, 0);  // OpenCV's own scan
  // Both passes on one integral image and one bound evaluator: the coarse stages on every other
  // corner of OpenCV's grid (with its skip after a first-stage failure), then the whole cascade
  // on OpenCV's grid within two of its steps of a corner they accept.
  return refine_hits(cascade, level.size(), window, grid_hits(cascade, level.size(), window, 2 * grid, stages),
                     kRefineSteps * grid, grid);
}

std::vector<cv::Rect> CascadeScanner::coarse_fine_hits(const cv::Mat& grey, const ScanParams& p) {
  const cv::Size window = cascade_.getOriginalWindowSize();
  const cv::Size max_object = p.max_size > 0 ? cv::Size(p.max_size, p.max_size) : grey.size();
  std::vector<cv::Rect> hits;
  // detectMultiScaleNoGrouping's levels: the same factors, sizes and rounding, each level's
  // image resized from the frame with the bit-exact bilinear resize, which is what OpenCV 4.6
  // does (plain INTER_LINEAR differs in a few windows; test_detect_cascade_scan compares them).
  for (double factor = 1.0;; factor *= p.scale_factor) {
    const cv::Size side(cvRound(window.width * factor), cvRound(window.height * factor));
    if (side.width > max_object.width || side.height > max_object.height || side.width > grey.cols ||
        side.height > grey.rows)
      break;
    if (side.width < p.min_size || side.height < p.min_size) continue;
    const auto scale = static_cast<float>(factor);
    const cv::Size level_size(cvRound(static_cast<float>(grey.cols) / scale),
                              cvRound(static_cast<float>(grey.rows) / scale));
    cv::Mat level;
    cv::resize(grey, level, level_size, 1.0 / scale, 1.0 / scale, cv::INTER_LINEAR_EXACT);
    if (level.cols < window.width || level.rows < window.height) break;
    // OpenCV's grid: 2 pixels of the level below scale 2, 1 pixel from 2 up.
    const std::vector<cv::Point> corners =
        scale >= 2.f ? level_corners(level, 1, coarse_stages_) : level_corners(level, 2, small_coarse_stages_);
    for (const cv::Point& c : corners)
      hits.emplace_back(cvRound(static_cast<float>(c.x) * scale), cvRound(static_cast<float>(c.y) * scale),
                        side.width, side.height);
  }
  return hits;
}

std::pair<int, int> face_size_limits(cv::Size size, int min_size, double min_fraction,
                                     double max_fraction) {
  const int side = std::min(size.width, size.height);
  const int lo = std::max(min_size, static_cast<int>(std::lround(min_fraction * side)));
  const int hi = static_cast<int>(std::lround(max_fraction * side));
  return {lo, std::max(lo, hi)};
}

}  // namespace minder::core::detail
