// The pipeline stage "tracking": owns a FaceDetector and the MultiFaceTracker, decides per
// frame whether the detector scans the whole frame (every `full_detect_interval` frames, and on
// every frame while no track is alive when `full_detect_when_empty`) or only the search windows
// around the live tracks (region mode, every `region_detect_interval` frames, at most
// `region_detect_max_tracks` tracks' windows per frame, longest-unsearched first — see
// RefreshScheduler), and fills FrameResult::detections and FrameResult::tracks.
// Sweeps: with `full_detect_slices` = n > 1 a full scan is the detector's plan_sweep of n slices,
// one slice per frame on n consecutive frames, the tracks' region scans beside each slice (a face
// both found keeps the region scan's box), so no frame pays the whole scan; a sweep that is due
// while one is under way is not restarted. With no track alive (and `full_detect_when_empty`)
// sweeps follow each other without a pause.
// With `region_detect_settled_interval` n > 1, a settled track (confirmed, not provisional, and
// detected on the frame of its last region scan) is scanned only every n frames: its particle
// filter and silence bridge carry it in between. A track its last scan missed, a tentative or
// provisional one, and an occluded one are scanned on every region frame (within the budget).
// Region scans with `region_size_ratio` r > 0 ask the detector only for faces of the track's
// size (box width / r .. x r), which methods that scan scales use to skip the other levels.
// With `region_detector` set, the search windows in which the detector found nothing are
// scanned again with that method (the rest of `detector`'s parameters): a live track already
// says a face is there, so a more permissive method may confirm it where the detector cannot.
// Its detections may correct live tracks but never start one (MultiFaceTracker::update's
// `support`); they are reported in FrameResult::detections too. Empty = no second scan.
// With `tracker.candidates.enabled` the tracker also gets the detector's candidates (faces it saw
// but could not confirm, FaceDetector::scan), which may start provisional tracks
// (CandidateBirthParams): from every full-scan slice, and on region frames from the windows in
// which the detector confirmed nothing, scanned again for faces of the track's size (x/÷ 1.5).
// They are not reported in FrameResult::detections.
// Working resolution: with `working_width` > 0 a wider frame is downscaled to that width (aspect
// kept) once per frame, detection and tracking run on the small copy, and every box and
// velocity is scaled back, so results are always in pixels of the frame given. The detector's
// pixel sizes (min_size) then apply to the small copy. 0 = the frame as it is.
// Threads: a frame's detection (a slice of a sweep of several, or the region windows) runs
// beside the tracker's per-face steps (run_concurrently; the windows are taken from the boxes
// before the step, as with one thread), then the detections are associated; a full scan in one
// piece runs before the steps, with OpenCV's pool for its own loops. The search windows are scanned one
// detector instance per thread (DetectorPool), with the same detections as one instance, and
// the windows and the faces' steps are shared out between the threads as they free up. The
// result is the same for any thread count.
// Track::identity is left to the recognition stage, which keeps its votes per Track::id.
// Not thread-safe: runs on the perception strand like every Stage.
#pragma once

#include <minder/core/detect/detector_pool.hpp>
#include <minder/core/detect/params.hpp>
#include <minder/core/face_detector.hpp>
#include <minder/core/stage.hpp>
#include <minder/core/track/refresh_scheduler.hpp>
#include <minder/core/track/tracker.hpp>

#include <map>
#include <memory>
#include <optional>

namespace minder::core::track {

struct TrackingStageParams {
  DetectorParams detector;
  TrackerParams tracker;
  int full_detect_interval = 10;     // frames between full-frame detections (1 = every frame)
  int region_detect_interval = 1;    // frames between region detections in between (0 = never)
  bool full_detect_when_empty = true;
  int region_detect_max_tracks = 0;  // tracks whose window is searched per region frame (0 = all)
  int working_width = 0;             // detect and track on a copy at most this wide (0 = as given)
  int full_detect_slices = 1;        // a full scan is spread over this many frames (FaceDetector::plan_sweep)
  double region_size_ratio = 0.0;    // region scans look for faces box width / r .. x r (0 = any size)
  // Frames between two region scans of a settled track (confirmed, and detected on the frame of
  // its last region scan); the other tracks are scanned on every region frame. 1 = no difference.
  int region_detect_settled_interval = 1;
  std::optional<DetectorMethod> region_detector;  // second region scan where the detector found nothing

  bool operator==(const TrackingStageParams&) const = default;
};

class TrackingStage final : public Stage {
 public:
  // Builds the detector with create_face_detector (throws std::invalid_argument on bad params).
  explicit TrackingStage(const TrackingStageParams& params);
  // With a given detector (tests, evaluation); `detector` must not be null. Its region scans
  // run on this one instance. The region detector is built from `params.region_detector`, or
  // given (null = none; then `params.region_detector` is ignored).
  TrackingStage(std::unique_ptr<FaceDetector> detector, const TrackingStageParams& params);
  TrackingStage(std::unique_ptr<FaceDetector> detector, std::unique_ptr<FaceDetector> region_detector,
                const TrackingStageParams& params);

  [[nodiscard]] std::string_view name() const override { return "tracking"; }
  void process(const Frame& frame, FrameResult& result) override;

  // Starts a confirmed track on `box` before the next frame is processed (eval --init gt).
  int seed(const Frame& frame, const cv::Rect2f& box);
  [[nodiscard]] const MultiFaceTracker& tracker() const { return tracker_; }
  // Milliseconds spent so far in the tracker alone and in the detector alone.
  [[nodiscard]] double tracking_ms() const { return tracking_ms_; }
  [[nodiscard]] double detection_ms() const { return detection_ms_; }

 private:
  TrackingStage(DetectorPool detectors, std::unique_ptr<FaceDetector> region_detector,
                const TrackingStageParams& params);
  // The live tracks that may be region-scanned on frame `frame` (region_detect_settled_interval),
  // in id order; forgets the scans of tracks that died.
  [[nodiscard]] std::vector<int> region_candidates(long long frame);

  DetectorPool detectors_;
  std::unique_ptr<FaceDetector> region_detector_;  // null: none; one instance, the main thread's
  TrackingStageParams params_;
  MultiFaceTracker tracker_;
  RefreshScheduler region_schedule_;
  struct RegionScan {
    std::uint64_t frame = 0;
    double t = 0.0;
  };
  std::map<int, RegionScan> region_scans_;  // track id -> its last region scan
  std::vector<ScanSlice> sweep_;  // the full scan under way, slice `next_slice_` next
  std::size_t next_slice_ = 0;
  cv::Size sweep_size_;
  std::uint64_t frames_ = 0;
  double tracking_ms_ = 0.0;
  double detection_ms_ = 0.0;
};

}  // namespace minder::core::track
