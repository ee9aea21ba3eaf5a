// Afroze & Hoque's object detector for the scene in front of the person: Sobel edges ->
// dilation and erosion -> threshold and binarisation -> outer contours -> bounding boxes of the
// contours whose area is within bounds, numbered left to right. A pure function; thread-safe.
#pragma once

#include <opencv2/core.hpp>

#include <vector>

namespace minder::core::attention {

struct ObjectDetectorParams {
  int sobel_ksize = 3;          // 1, 3, 5 or 7
  int morph_size = 5;           // square structuring element, pixels
  int dilate_iterations = 2;    // closes gaps in an object's outline
  int erode_iterations = 1;     // then thins it back, dropping isolated edge noise
  double edge_threshold = 40.0; // on the 8-bit gradient magnitude
  double min_area = 400.0;      // contour area bounds, pixels²
  double max_area_fraction = 0.5;  // of the image area

  bool operator==(const ObjectDetectorParams&) const = default;
};

// Boxes of the objects found in `scene` (BGR or grey), sorted by their left edge.
[[nodiscard]] std::vector<cv::Rect> detect_objects(const cv::Mat& scene, const ObjectDetectorParams& params = {});

}  // namespace minder::core::attention
