// The pipeline stage "tracking": owns a FaceDetector and the MultiFaceTracker, decides per
// frame whether the detector scans the whole frame (every `full_detect_interval` frames, and on
// every frame while no track is alive when `full_detect_when_empty`) or only the search windows
// around the live tracks (region mode, every `region_detect_interval` frames, at most
// `region_detect_max_tracks` tracks' windows per frame, longest-unsearched first — see
// RefreshScheduler), and fills FrameResult::detections and FrameResult::tracks.
// Working resolution: with `working_width` > 0 a wider frame is downscaled to that width (aspect
// kept) once per frame, detection and tracking run on the small copy, and every box and
// velocity is scaled back, so results are always in pixels of the frame given. The detector's
// pixel sizes (min_size) then apply to the small copy. 0 = the frame as it is.
// Track::identity is left to the recognition stage, which keeps its votes per Track::id.
// Not thread-safe: runs on the perception strand like every Stage.
#pragma once

#include <minder/core/detect/params.hpp>
#include <minder/core/face_detector.hpp>
#include <minder/core/stage.hpp>
#include <minder/core/track/refresh_scheduler.hpp>
#include <minder/core/track/tracker.hpp>

#include <memory>

namespace minder::core::track {

struct TrackingStageParams {
  DetectorParams detector;
  TrackerParams tracker;
  int full_detect_interval = 10;     // frames between full-frame detections (1 = every frame)
  int region_detect_interval = 1;    // frames between region detections in between (0 = never)
  bool full_detect_when_empty = true;
  int region_detect_max_tracks = 0;  // tracks whose window is searched per region frame (0 = all)
  int working_width = 0;             // detect and track on a copy at most this wide (0 = as given)
};

class TrackingStage final : public Stage {
 public:
  // Builds the detector with create_face_detector (throws std::invalid_argument on bad params).
  explicit TrackingStage(const TrackingStageParams& params);
  // With a given detector (tests, evaluation); `detector` must not be null.
  TrackingStage(std::unique_ptr<FaceDetector> detector, const TrackingStageParams& params);

  [[nodiscard]] std::string_view name() const override { return "tracking"; }
  void process(const Frame& frame, FrameResult& result) override;

  // Starts a confirmed track on `box` before the next frame is processed (eval --init gt).
  int seed(const Frame& frame, const cv::Rect2f& box);
  [[nodiscard]] const MultiFaceTracker& tracker() const { return tracker_; }
  // Milliseconds spent so far in the tracker alone and in the detector alone.
  [[nodiscard]] double tracking_ms() const { return tracking_ms_; }
  [[nodiscard]] double detection_ms() const { return detection_ms_; }

 private:
  std::unique_ptr<FaceDetector> detector_;
  TrackingStageParams params_;
  MultiFaceTracker tracker_;
  RefreshScheduler region_schedule_;
  std::uint64_t frames_ = 0;
  double tracking_ms_ = 0.0;
  double detection_ms_ = 0.0;
};

}  // namespace minder::core::track
