#include "region_detector.hpp"

#include <minder/core/detect/grouping.hpp>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <stdexcept>

namespace minder::core::detail {

namespace {
// Two regions that both contain a face report it twice, nearly the same box: far above this.
constexpr float kDuplicateIou = 0.5f;
}  // namespace

void require_image(const cv::Mat& image) {
  if (image.empty() || (image.type() != CV_8UC1 && image.type() != CV_8UC3))
    throw std::invalid_argument("face detector: expected a non-empty BGR 8UC3 or grey 8UC1 image");
}

cv::Mat to_grey(const cv::Mat& image) {
  if (image.type() == CV_8UC1) return image;
  cv::Mat grey;
  cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  return grey;
}

cv::Mat to_bgr(const cv::Mat& image) {
  if (image.type() == CV_8UC3) return image;
  cv::Mat bgr;
  cv::cvtColor(image, bgr, cv::COLOR_GRAY2BGR);
  return bgr;
}

std::vector<Detection> RegionDetector::detect(const cv::Mat& image) {
  require_image(image);
  return detect_roi(image, cv::Rect(0, 0, image.cols, image.rows));
}

std::vector<Detection> RegionDetector::detect(const cv::Mat& image,
                                              const std::vector<cv::Rect>& regions) {
  std::vector<ScanSlice> slices;
  slices.reserve(regions.size());
  for (const cv::Rect& r : regions) slices.push_back({r});
  return detect(image, slices);
}

std::vector<Detection> RegionDetector::detect(const cv::Mat& image, const std::vector<ScanSlice>& slices) {
  require_image(image);
  std::vector<std::vector<Detection>> found;
  found.reserve(slices.size());
  for (const ScanSlice& s : slices) found.push_back(detect_slice(image, s));
  return merge_slices(std::move(found));
}

std::vector<Detection> RegionDetector::detect_slice(const cv::Mat& image, const ScanSlice& slice) {
  require_image(image);
  const cv::Rect roi = slice.roi & cv::Rect(0, 0, image.cols, image.rows);
  if (roi.area() == 0) return {};
  return slice.min_size > 0 || slice.max_size > 0 ? detect_sized(image, roi, slice.min_size, slice.max_size)
                                                  : detect_roi(image, roi);
}

std::vector<Detection> merge_slices(std::vector<std::vector<Detection>> per_slice) {
  std::vector<Detection> all;
  for (auto& found : per_slice) all.insert(all.end(), found.begin(), found.end());
  return per_slice.size() > 1 ? suppress_overlaps(std::move(all), kDuplicateIou) : all;
}

ScanResult RegionDetector::scan(const cv::Mat& image, const std::vector<ScanSlice>& slices) {
  require_image(image);
  std::vector<ScanResult> found;
  found.reserve(slices.size());
  for (const ScanSlice& s : slices) found.push_back(scan_slice(image, s));
  return merge_scans(std::move(found));
}

ScanResult RegionDetector::scan_slice(const cv::Mat& image, const ScanSlice& slice) {
  require_image(image);
  const cv::Rect roi = slice.roi & cv::Rect(0, 0, image.cols, image.rows);
  if (roi.area() == 0) return {};
  return scan_sized(image, roi, slice.min_size, slice.max_size, slice.new_faces);
}

ScanResult merge_scans(std::vector<ScanResult> per_slice) {
  std::vector<std::vector<Detection>> faces, candidates;
  for (ScanResult& r : per_slice) {
    faces.push_back(std::move(r.faces));
    candidates.push_back(std::move(r.candidates));
  }
  ScanResult out{merge_slices(std::move(faces)), merge_slices(std::move(candidates))};
  // A slice may see as a candidate a face another slice confirmed (cut by its edge, or outside
  // its size bounds): the face wins.
  std::erase_if(out.candidates, [&](const Detection& c) {
    return std::any_of(out.faces.begin(), out.faces.end(), [&](const Detection& f) {
      return iou(f.box, c.box) > kDuplicateIou || f.box.contains((c.box.tl() + c.box.br()) * 0.5f);
    });
  });
  return out;
}

ScanResult RegionDetector::scan_sized(const cv::Mat& image, const cv::Rect& roi, int min_size, int max_size,
                                      bool /*new_faces*/) {
  return {min_size > 0 || max_size > 0 ? detect_sized(image, roi, min_size, max_size) : detect_roi(image, roi), {}};
}

std::vector<Detection> RegionDetector::detect_sized(const cv::Mat& image, const cv::Rect& roi, int /*min_size*/,
                                                    int /*max_size*/) {
  return detect_roi(image, roi);
}

}  // namespace minder::core::detail
