#include "cascade_scanner.hpp"

#include <minder/core/detect/grouping.hpp>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

namespace minder::core::detail {

CascadeScanner::CascadeScanner(const std::string& path) {
  if (!std::filesystem::is_regular_file(path))
    throw std::invalid_argument("cascade file not found: " + path);
  if (!cascade_.load(path)) throw std::invalid_argument("not a readable cascade: " + path);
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

std::pair<int, int> face_size_limits(cv::Size size, int min_size, double min_fraction,
                                     double max_fraction) {
  const int side = std::min(size.width, size.height);
  const int lo = std::max(min_size, static_cast<int>(std::lround(min_fraction * side)));
  const int hi = static_cast<int>(std::lround(max_fraction * side));
  return {lo, std::max(lo, hi)};
}

}  // namespace minder::core::detail
