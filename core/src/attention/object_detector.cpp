#include <minder/core/attention/object_detector.hpp>

#include <opencv2/imgproc.hpp>

#include <algorithm>

namespace minder::core::attention {

std::vector<cv::Rect> detect_objects(const cv::Mat& scene, const ObjectDetectorParams& params) {
  if (scene.empty()) return {};
  cv::Mat grey;
  if (scene.channels() == 1) grey = scene;
  else cv::cvtColor(scene, grey, cv::COLOR_BGR2GRAY);

  cv::Mat gx, gy, ax, ay, edges;
  cv::Sobel(grey, gx, CV_16S, 1, 0, params.sobel_ksize);
  cv::Sobel(grey, gy, CV_16S, 0, 1, params.sobel_ksize);
  cv::convertScaleAbs(gx, ax);
  cv::convertScaleAbs(gy, ay);
  cv::addWeighted(ax, 0.5, ay, 0.5, 0.0, edges);

  const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(params.morph_size, params.morph_size));
  cv::dilate(edges, edges, kernel, cv::Point(-1, -1), params.dilate_iterations);
  cv::erode(edges, edges, kernel, cv::Point(-1, -1), params.erode_iterations);

  cv::Mat binary;
  cv::threshold(edges, binary, params.edge_threshold, 255, cv::THRESH_BINARY);

  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(binary, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
  const double max_area = params.max_area_fraction * static_cast<double>(scene.total());
  std::vector<cv::Rect> boxes;
  for (const auto& c : contours) {
    const double area = cv::contourArea(c);
    if (area >= params.min_area && area <= max_area) boxes.push_back(cv::boundingRect(c));
  }
  std::sort(boxes.begin(), boxes.end(), [](const cv::Rect& a, const cv::Rect& b) { return a.x < b.x; });
  return boxes;
}

}  // namespace minder::core::attention
