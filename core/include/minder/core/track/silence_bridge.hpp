// Carries one face across detector silence (occlusion, a hat, a turned head: frames on which no
// detection supports the track) with an appearance model that survives it: a kernelized
// correlation filter on grey features (GreyKcf, computed as OpenCV's KCF with grey features, on
// the face's window only), used by the particle filter as a corrector cue. KCF has no scale
// search: its box keeps the remembered size, so the box cannot grow while no detection measures
// the scale.
//
// Contract: remember() is called with every detection the track accepts; it keeps only the box
// (and the frame's size): a KCF takes its first sample on its first update, so the detection's
// frame is never needed. The first follow() after a remember() starts a fresh filter at the
// remembered box, takes its first sample on the frame given and returns the remembered box;
// every further follow() runs one filter update and returns the filter's box (the remembered
// size at the filter's peak), or nullopt when the filter reports a failure or has nothing to
// follow. So the filter is re-initialised only from detections, never from its own output. The
// box trails the face by its motion between the detection and the first follow(), so the
// particle filter calls follow() from the first silent frame on (one frame's motion), even
// before it lets the bridge correct its estimate.
// Deterministic. Not thread-safe: one instance per track.
#pragma once

#include <minder/core/track/grey_kcf.hpp>

#include <opencv2/core.hpp>

#include <optional>

namespace minder::core::track {

class SilenceBridge {
 public:
  void remember(const cv::Mat& image, const cv::Rect2f& box);
  [[nodiscard]] std::optional<cv::Rect2f> follow(const cv::Mat& image);
  // Drops the filter and the remembered box (until the next detection).
  void forget();

 private:
  std::optional<cv::Rect2f> box_;  // of the last remembered detection
  cv::Size frame_;                 // the size of its frame
  std::optional<GreyKcf> filter_;
};

}  // namespace minder::core::track
