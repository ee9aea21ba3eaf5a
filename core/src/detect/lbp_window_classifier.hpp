// An OpenCV LBP cascade (new format, stumps over 256-category multi-block LBP codes, as
// opencv_traincascade writes it) evaluated at single windows of one integral image, with
// OpenCV's arithmetic (predictCategoricalStump: the same codes, float sums in the same order,
// the same stage thresholds), so it accepts exactly the windows detectMultiScale accepts at
// those corners. For checking a few chosen windows; a whole-image scan is OpenCV's job.
// Immutable after construction: accepts() is thread-safe.
#pragma once

#include <opencv2/core.hpp>

#include <array>
#include <string>
#include <vector>

namespace minder::core::detail {

class LbpWindowClassifier {
 public:
  // Throws std::invalid_argument when the file is not a stump-based LBP cascade.
  explicit LbpWindowClassifier(const std::string& path);

  // Whether the window of size window() with its top-left corner at `corner` passes every
  // stage. `sum` = cv::integral(image, sum, CV_32S) of the image the window lies in; the window
  // must lie inside that image.
  [[nodiscard]] bool accepts(const cv::Mat& sum, cv::Point corner) const;
  [[nodiscard]] cv::Size window() const { return window_; }

 private:
  struct Stump {
    int feature;
    float left, right;                 // leaf taken when the code is / is not in the subset
    std::array<int, 8> subset;         // 256-bit category set
  };
  struct Stage {
    float threshold;
    std::vector<Stump> stumps;
  };

  cv::Size window_;
  std::vector<cv::Rect> features_;     // top-left cell of each 3 x 3 block grid
  std::vector<Stage> stages_;
};

}  // namespace minder::core::detail
