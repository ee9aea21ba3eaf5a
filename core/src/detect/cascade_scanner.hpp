// One OpenCV cascade (Haar or LBP) and the scan of a grey image with it, shared by the Viola-Jones
// detector and the fused detector. Not thread-safe (cv::CascadeClassifier is not).
#pragma once

#include "lbp_window_classifier.hpp"

#include <minder/core/detect/params.hpp>
#include <minder/core/types.hpp>

#include <opencv2/objdetect.hpp>

#include <optional>
#include <string>
#include <vector>

namespace minder::core::detail {

struct ScanParams {
  HaarGrouping grouping = HaarGrouping::opencv;
  double scale_factor = 1.1;
  int min_neighbors = 3;
  double cluster_distance = 0.3;
  int min_size = 24;
  int max_size = 0;  // 0 = no limit
  // OpenCV steps its window by 2 pixels of the scaled image below scale 2 and by 1 pixel from
  // scale 2 up, so the large-face levels hold most of the windows. With `octaves`, a level of
  // scale s >= 2 is scanned on the image halved floor(log2 s) times instead, where its scale is
  // below 2: every level steps 2 scaled pixels (2 s pixels of the image), the same density
  // relative to the face as the small levels, at a quarter of the large levels' windows.
  bool octaves = false;
};

class CascadeScanner {
 public:
  // Throws std::invalid_argument when the file is missing or not a cascade, or when
  // `coarse_stages` or `small_coarse_stages` is not 0 or a stage count of that cascade (which
  // must then be LBP). coarse_stages > 0: raw_hits scans each level of scale >= 2 coarse-to-fine;
  // small_coarse_stages > 0: each level below scale 2 likewise (see raw_hits).
  explicit CascadeScanner(const std::string& path, int coarse_stages = 0, int small_coarse_stages = 0);

  // Faces in `grey` (8UC1), boxes in its coordinates.
  [[nodiscard]] std::vector<Detection> scan(const cv::Mat& grey, const ScanParams& params);
  // Every window the cascade accepts, ungrouped (scale_factor, sizes and octaves from `params`).
  // Without octaves and with coarse stages: detectMultiScale's levels (the same factors and
  // sizes, each level's image resized from the frame), each scanned on LbpWindowClassifier's
  // evaluator (lbp_grid_scan.hpp) on OpenCV's grid for that level (every other pixel below
  // scale 2, every pixel from 2 up, where most of a frame's windows are) and, where that
  // level's coarse stages are n > 0, coarse-to-fine: the first n stages on every other corner
  // of that grid, then the whole cascade on the grid within two of its steps of a corner they
  // accept (n = 0: the whole cascade on the grid, exactly OpenCV's scan). A window OpenCV
  // accepts is lost only when no coarse corner that near passes the first n stages; windows
  // OpenCV skips after a first-stage failure may be found in addition.
  [[nodiscard]] std::vector<cv::Rect> raw_hits(const cv::Mat& grey, const ScanParams& params);
  // The cascade's detection window (its smallest face), pixels.
  [[nodiscard]] cv::Size window() const { return cascade_.getOriginalWindowSize(); }

 private:
  [[nodiscard]] std::vector<cv::Rect> octave_hits(const cv::Mat& grey, const ScanParams& params);
  [[nodiscard]] std::vector<cv::Rect> coarse_fine_hits(const cv::Mat& grey, const ScanParams& params);
  // Window corners (in `level`'s pixels) the whole cascade accepts on the `grid`-pixel grid,
  // coarse-to-fine with `stages` coarse stages (0 = every corner of the grid).
  [[nodiscard]] std::vector<cv::Point> level_corners(const cv::Mat& level, int grid, int stages) const;

  cv::CascadeClassifier cascade_;
  std::optional<LbpWindowClassifier> fine_;  // empty = no coarse-to-fine scan
  int coarse_stages_ = 0, small_coarse_stages_ = 0;  // levels of scale >= 2 / below 2
};

// The [min, max] face size for a search over an image of `size`, from absolute and relative limits.
[[nodiscard]] std::pair<int, int> face_size_limits(cv::Size size, int min_size,
                                                   double min_fraction, double max_fraction);

}  // namespace minder::core::detail
