#include <minder/core/track/tracking_stage.hpp>

#include <minder/core/detect/factory.hpp>

#include <chrono>
#include <stdexcept>

namespace minder::core::track {
namespace {

double ms_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

TrackingStage::TrackingStage(const TrackingStageParams& params)
    : TrackingStage(create_face_detector(params.detector), params) {}

TrackingStage::TrackingStage(std::unique_ptr<FaceDetector> detector, const TrackingStageParams& params)
    : detector_(std::move(detector)), params_(params), tracker_(params.tracker) {
  if (!detector_) throw std::invalid_argument("tracking stage: no detector");
  if (params_.full_detect_interval < 1) throw std::invalid_argument("tracking stage: full_detect_interval < 1");
  if (params_.region_detect_interval < 0) throw std::invalid_argument("tracking stage: region_detect_interval < 0");
}

void TrackingStage::process(const Frame& frame, FrameResult& result) {
  const auto& image = frame.image;
  const bool empty = tracker_.tracks().empty();
  const auto k = static_cast<long long>(frames_++);
  const bool full = k % params_.full_detect_interval == 0 || (empty && params_.full_detect_when_empty);
  const bool region = !full && params_.region_detect_interval > 0 && k % params_.region_detect_interval == 0;

  std::vector<Detection> detections;
  const auto start = std::chrono::steady_clock::now();
  if (full) {
    detections = detector_->detect(image);
  } else if (region) {
    const auto regions = tracker_.search_regions(image.size());
    if (!regions.empty()) detections = detector_->detect(image, regions);
  }
  detection_ms_ += ms_since(start);

  const auto track_start = std::chrono::steady_clock::now();
  tracker_.update(image, frame.t, detections);
  tracking_ms_ += ms_since(track_start);

  result.detections.insert(result.detections.end(), detections.begin(), detections.end());
  result.tracks = tracker_.tracks();
}

int TrackingStage::seed(const Frame& frame, const cv::Rect2f& box) { return tracker_.seed(frame.image, frame.t, box); }

}  // namespace minder::core::track
