// The "attention" pipeline stage: for every track in FrameResult::tracks (except lost ones) it
// fits landmarks, estimates the head pose, smooths it per track, maps it to a target among the
// registry's objects and the robot, tracks dwell, and appends one TrackAttention per track to
// FrameResult::attention plus any start/end events to FrameResult::attention_events.
//
// Fit schedule: landmark fitting is the stage's cost, so at most `fit_budget` tracks are fitted
// per frame (0 = all) and a track at most every `fit_interval` frames (RefreshScheduler: new
// tracks first, then the longest waiting). A track not fitted on a frame repeats its last
// smoothed pose, with its target and dwell brought up to this frame; a track never fitted yet
// gets no entry. fit_budget 0 with fit_interval 1 fits every track on every frame.
// With a landmark detector that allows concurrent fits, a frame's fits run in parallel
// (parallel_for_each_index).
//
// Runs after the tracking stage. Like every stage it is used from one thread at a time; the
// ObjectRegistry it shares is itself thread-safe. A track whose landmarks cannot be fitted gets
// no entry on that frame.
#pragma once

#include <minder/core/attention/head_pose.hpp>
#include <minder/core/attention/landmark_detector.hpp>
#include <minder/core/attention/object_detector.hpp>
#include <minder/core/attention/object_registry.hpp>
#include <minder/core/attention/vfoa.hpp>
#include <minder/core/stage.hpp>

#include <memory>
#include <optional>

namespace minder::core::attention {

struct AttentionStageParams {
  std::optional<CameraIntrinsics> intrinsics;  // empty = default_intrinsics(frame size)
  PoseClassBounds pose_bounds;
  double smoothing = 0.6;  // weight of the newest pose in the per-track exponential average, (0, 1]
  VfoaParams vfoa;
  // Run the object detector on the main frame every `detect_every` frames (scene = main camera);
  // off when objects come from a separate scene source or only from registration.
  bool detect_objects = false;
  int detect_every = 15;
  ObjectDetectorParams objects;
  bool keep_landmarks = false;  // copy the 68 points into TrackAttention::landmarks
  int fit_budget = 0;           // tracks fitted per frame (0 = all)
  int fit_interval = 1;         // frames between two fits of one track (>= 1)

  bool operator==(const AttentionStageParams&) const = default;
};

[[nodiscard]] std::unique_ptr<Stage> make_attention_stage(const AttentionStageParams& params,
                                                          std::shared_ptr<LandmarkDetector> landmarks,
                                                          std::shared_ptr<ObjectRegistry> objects);

}  // namespace minder::core::attention
