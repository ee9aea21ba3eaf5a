// An OpenCV LBP cascade (new format, stumps over 256-category multi-block LBP codes, as
// opencv_traincascade writes it) evaluated at single windows of one integral image, with
// OpenCV's arithmetic (predictCategoricalStump: the same codes, float sums in the same order,
// the same stage thresholds), so it accepts exactly the windows detectMultiScale accepts at
// those corners. Its first stages alone are the cheaper filter of a coarse-to-fine scan.
// Immutable after construction: accepts() and bind() are thread-safe; a Bound is read-only too.
#pragma once

#include <opencv2/core.hpp>

#include <array>
#include <string>
#include <vector>

namespace minder::core::detail {

class LbpWindowClassifier {
  struct Stump {
    int feature;
    float left, right;                 // leaf taken when the code is / is not in the subset
    std::array<int, 8> subset;         // 256-bit category set
  };
  struct Stage {
    float threshold;
    std::vector<Stump> stumps;
  };

 public:
  // Throws std::invalid_argument when the file is not a stump-based LBP cascade.
  explicit LbpWindowClassifier(const std::string& path);

  // The classifier over one integral image (cv::integral(image, sum, CV_32S)): every feature's
  // 16 corner offsets resolved once for that image's row step, so that a window costs only its
  // lookups (what OpenCV's LBPEvaluator does per level). Valid while `sum` and the classifier live.
  class Bound {
   public:
    // Stages, in order, that the window with its top-left corner at `corner` passes, stopping
    // at the first it fails or after `max_stages` (0 = every stage). The window must lie inside
    // the image.
    [[nodiscard]] int stages_passed(cv::Point corner, int max_stages = 0) const;
    [[nodiscard]] bool accepts(cv::Point corner) const { return stages_passed(corner) == stage_count(); }
    [[nodiscard]] int stage_count() const { return static_cast<int>(stages_->size()); }

   private:
    friend class LbpWindowClassifier;
    Bound(const cv::Mat& sum, const std::vector<Stage>& stages, std::vector<std::array<int, 16>> offsets)
        : sum_(sum), stages_(&stages), offsets_(std::move(offsets)) {}
    cv::Mat sum_;
    const std::vector<Stage>* stages_;
    std::vector<std::array<int, 16>> offsets_;  // per feature, in ints from the window corner
  };
  [[nodiscard]] Bound bind(const cv::Mat& sum) const;

  // Whether the window at `corner` passes every stage (binds `sum` for this one window).
  [[nodiscard]] bool accepts(const cv::Mat& sum, cv::Point corner) const { return bind(sum).accepts(corner); }
  [[nodiscard]] cv::Size window() const { return window_; }
  [[nodiscard]] int stage_count() const { return static_cast<int>(stages_.size()); }

 private:
  cv::Size window_;
  std::vector<cv::Rect> features_;     // top-left cell of each 3 x 3 block grid
  std::vector<Stage> stages_;
};

}  // namespace minder::core::detail
