// Carries one face across detector silence (occlusion, a hat, a turned head: frames on which no
// detection supports the track) with an appearance model that survives it: OpenCV's KCF
// correlation filter on grey features (opencv_contrib `tracking`), used by the particle filter
// as a corrector cue. KCF has no scale search: its box keeps the remembered size, so the box
// cannot grow while no detection measures the scale.
//
// Contract: remember() is called with every detection the track accepts; it only keeps the frame
// and box (no training: a track detected on every frame pays a frame copy). The first follow()
// after a remember() sets up a fresh filter on the remembered frame and box; OpenCV's KCF takes
// its first sample on that first update (so on the frame given, at the remembered box) and
// returns the remembered box; every further follow() runs one filter update and returns the
// filter's box (the remembered size at the filter's peak), or nullopt when the filter reports a
// failure or has nothing to follow. So the filter is re-initialised only from detections, never
// from its own output. The box trails the face by its motion between the detection and the
// first silent frame (a few pixels: the bridge starts a few frames after the last detection).
// Deterministic. Not thread-safe: one instance per track.
#pragma once

#include <opencv2/core.hpp>
#include <opencv2/tracking.hpp>

#include <optional>

namespace minder::core::track {

class SilenceBridge {
 public:
  void remember(const cv::Mat& image, const cv::Rect2f& box);
  [[nodiscard]] std::optional<cv::Rect2f> follow(const cv::Mat& image);
  // Drops the filter and the remembered frame (until the next detection).
  void forget();

 private:
  cv::Mat frame_;  // of the last remembered detection, until the filter is set up
  cv::Rect2f box_;
  cv::Ptr<cv::Tracker> filter_;
};

}  // namespace minder::core::track
