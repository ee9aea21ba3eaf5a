// A correlation-filter face tracker (OpenCV's CSRT, opencv_contrib `tracking`) as a
// TargetTracker, beside the particle filter and CAMSHIFT: not in the source papers, measured against
// them by `minder-eval tracking` (docs/evaluation.md).
//
// reset() trains the filter on the face box; step() runs one filter update. When the filter
// reports a failure (peak-to-sidelobe ratio below its threshold) the box
// coasts on the velocity and the face counts as unseen, but the tracker keeps trying on the next
// frames (it never hands the face back: the track's unseen timer decides). correct() moves the
// box `detection_gain` of the way onto an associated detection and retrains the filter there
// (a correlation filter cannot be pulled onto a new position without retraining), unless the
// detection agrees with the filter (IoU >= `retrain_below_iou`; the default 1 retrains on every
// detection: retraining only on disagreement tracked no better and was not cheaper).
// appearance_at() compares the colour/intensity and edge histograms of Fahn & Wang's cues (the face
// model learnt on reset and adapted on corrections), so association costs are on the same
// scale as the particle filter's. The box keeps the detection's aspect ratio.
// Deterministic (the filters draw no random numbers). Not thread-safe: one instance per track.
#pragma once

#include <minder/core/track/appearance.hpp>
#include <minder/core/track/target.hpp>

#include <memory>

namespace minder::core::track {

struct CorrelationParams {
  double detection_gain = 0.8;     // how far a detection pulls the box onto itself
  double detection_adapt = 0.3;    // face-model learning rate from an associated detection
  double velocity_smoothing = 0.6; // weight of the old velocity in its running estimate
  double retrain_below_iou = 1.0;  // a detection overlapping the box less retrains the filter
  double edge_weight = 0.3;        // of the edge cue in appearance_at (the rest: colour/intensity)
  CueParams cues;

  bool operator==(const CorrelationParams&) const = default;
};

[[nodiscard]] std::unique_ptr<TargetTracker> make_correlation_tracker(const CorrelationParams& params);

}  // namespace minder::core::track
