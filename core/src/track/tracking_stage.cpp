#include <minder/core/track/tracking_stage.hpp>

#include <minder/core/detect/factory.hpp>
#include <minder/core/parallel.hpp>
#include <minder/core/track/box_geometry.hpp>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <chrono>
#include <stdexcept>

namespace minder::core::track {
namespace {

// Region windows searched for candidates look for faces of the track's size, within this factor.
constexpr double kCandidateSizeRatio = 1.5;

double ms_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

cv::Rect2f scaled(const cv::Rect2f& r, float s) { return {r.x * s, r.y * s, r.width * s, r.height * s}; }

// Working-copy scale of a frame `width` pixels wide: 1 unless it is wider than `working_width`.
double working_scale(int width, int working_width) {
  return working_width > 0 && width > working_width ? static_cast<double>(working_width) / width : 1.0;
}

std::unique_ptr<FaceDetector> make_region_detector(const TrackingStageParams& params) {
  if (!params.region_detector) return nullptr;
  DetectorParams p = params.detector;
  p.method = *params.region_detector;
  return create_face_detector(p);
}

// The stage's detector settings: without candidate births the fused detector need not load
// (nor run) its candidate cascade.
DetectorParams scanning_params(const TrackingStageParams& params) {
  DetectorParams p = params.detector;
  if (!params.tracker.candidates.enabled) p.fused.candidate_cascade.clear();
  return p;
}

}  // namespace

TrackingStage::TrackingStage(const TrackingStageParams& params)
    : TrackingStage(DetectorPool(create_face_detector(scanning_params(params)),
                                 [detector = scanning_params(params)] { return create_face_detector(detector); }),
                    make_region_detector(params), params) {}

TrackingStage::TrackingStage(std::unique_ptr<FaceDetector> detector, const TrackingStageParams& params)
    : TrackingStage(DetectorPool(std::move(detector)), make_region_detector(params), params) {}

TrackingStage::TrackingStage(std::unique_ptr<FaceDetector> detector, std::unique_ptr<FaceDetector> region_detector,
                             const TrackingStageParams& params)
    : TrackingStage(DetectorPool(std::move(detector)), std::move(region_detector), params) {}

TrackingStage::TrackingStage(DetectorPool detectors, std::unique_ptr<FaceDetector> region_detector,
                             const TrackingStageParams& params)
    : detectors_(std::move(detectors)),
      region_detector_(std::move(region_detector)),
      params_(params),
      tracker_(params.tracker),
      region_schedule_(params.region_detect_max_tracks, 1) {
  if (params_.full_detect_interval < 1) throw std::invalid_argument("tracking stage: full_detect_interval < 1");
  if (params_.region_detect_interval < 0) throw std::invalid_argument("tracking stage: region_detect_interval < 0");
  if (params_.working_width < 0) throw std::invalid_argument("tracking stage: working_width < 0");
  if (params_.full_detect_slices < 1) throw std::invalid_argument("tracking stage: full_detect_slices < 1");
  if (params_.region_detect_settled_interval < 1)
    throw std::invalid_argument("tracking stage: region_detect_settled_interval < 1");
  if (params_.region_size_ratio != 0.0 && params_.region_size_ratio < 1.0)
    throw std::invalid_argument("tracking stage: region_size_ratio must be 0 or >= 1");
}

void TrackingStage::process(const Frame& frame, FrameResult& result) {
  const double s = working_scale(frame.image.cols, params_.working_width);
  cv::Mat image = frame.image;
  // INTER_AREA: the small copy averages the pixels it drops, so it keeps the edges and colour
  // statistics the cues use instead of aliasing them.
  if (s < 1.0) cv::resize(frame.image, image, {}, s, s, cv::INTER_AREA);

  const auto live = tracker_.tracks();
  const auto k = static_cast<long long>(frames_++);
  const bool due = k % params_.full_detect_interval == 0 || (live.empty() && params_.full_detect_when_empty);
  // A frame-size change (a new source) abandons the sweep planned for the old size.
  if (image.size() != sweep_size_) next_slice_ = sweep_.size();
  if (due && next_slice_ == sweep_.size()) {
    sweep_ = detectors_.primary().plan_sweep(image.size(), params_.full_detect_slices);
    sweep_size_ = image.size();
    next_slice_ = 0;
  }
  const bool sweeping = next_slice_ < sweep_.size();
  // A sweep in slices leaves most of each frame's budget: the tracks' windows are scanned beside
  // it, so a sweep never holds back their detections (a track unseen for the sweep's length
  // would drift, a provisional one would time out). A whole-frame scan covers them itself.
  const bool region = (!sweeping || sweep_.size() > 1) && params_.region_detect_interval > 0 &&
                      k % params_.region_detect_interval == 0;

  // The windows come from the boxes before this frame's step: detection and the tracker's step
  // then run side by side (run_concurrently; both only read the image), their per-window and
  // per-face loops shared between the threads, so a slice of a sweep, which is one piece of
  // work, does not leave the other thread idle.
  const bool with_candidates = params_.tracker.candidates.enabled;
  std::optional<ScanSlice> slice;
  std::vector<ScanSlice> slices, sized;
  if (sweeping) {
    slice = sweep_[next_slice_++];
  }
  if (region) {
    const auto chosen = region_schedule_.select(region_candidates(k));
    for (const int id : chosen) region_scans_[id] = {static_cast<std::uint64_t>(k), frame.t};
    slices = tracker_.search_slices(image.size(), chosen, params_.region_size_ratio);
    // Candidates of the track's own size only: the cascade's cost is in its many levels.
    // They look at a face a track already holds: the detector's light candidate search.
    if (with_candidates) {
      sized = tracker_.search_slices(image.size(), chosen, kCandidateSizeRatio);
      for (ScanSlice& sl : sized) sl.new_faces = false;
    }
  }

  std::vector<Detection> detections;
  std::vector<Detection> support;     // the region detector's: may confirm live tracks, never birth
  std::vector<Detection> candidates;  // the detector's unconfirmed faces, when the tracker uses them
  const auto detect = [&] {
    const auto start = std::chrono::steady_clock::now();
    // Adds the region scans' faces to the slice's, but not a face twice (a duplicate could be
    // taken by a neighbouring track that had no detection of its own).
    const auto append = [](std::vector<Detection>& to, std::vector<Detection> from) {
      const std::size_t before = to.size();
      for (Detection& d : from)
        if (std::none_of(to.begin(), to.begin() + static_cast<std::ptrdiff_t>(before),
                         [&](const Detection& o) { return o.box.contains(centre(d.box)); }))
          to.push_back(std::move(d));
    };
    if (slice) {
      if (with_candidates) {
        ScanResult found = detectors_.scan(image, {*slice});
        detections = std::move(found.faces);
        candidates = std::move(found.candidates);
      } else {
        detections = detectors_.detect(image, {*slice});
      }
    }
    if (region) {
      // A track's own window sees its face whole; a slice may cut it (a band's edge, the
      // slice's size bounds) and box it worse. So for a face both found, the window's box wins.
      if (!slices.empty()) {
        std::vector<Detection> swept = std::move(detections);
        detections = detectors_.detect(image, slices);
        append(detections, std::move(swept));
      }
      // The windows in which the detector confirmed nothing: a live track says a face is there.
      const auto bare = [&](std::vector<ScanSlice> from) {
        std::erase_if(from, [&](const ScanSlice& sl) {
          return std::any_of(detections.begin(), detections.end(),
                             [&](const Detection& d) { return sl.roi.contains(cv::Point(centre(d.box))); });
        });
        return from;
      };
      if (with_candidates) {
        const auto windows = bare(sized);
        if (!windows.empty()) append(candidates, detectors_.scan(image, windows).candidates);
      }
      if (region_detector_) {
        const auto windows = bare(slices);
        if (!windows.empty()) support = region_detector_->detect(image, windows);
      }
    }
    detection_ms_ += ms_since(start);
  };
  const auto step = [&] {
    const auto start = std::chrono::steady_clock::now();
    tracker_.advance(image, frame.t);
    tracking_ms_ += ms_since(start);
  };
  // A full scan in one piece (full_detect_slices 1) is the frame's big job: it keeps OpenCV's
  // pool for its own loops (the candidate cascade splits its rows), which run serially inside
  // ours; beside the steps it would leave the other thread idle while the scan runs serially.
  // Either way one thread gives the same order.
  if (slice && sweep_.size() == 1) {
    detect();
    step();
  } else {
    run_concurrently({detect, step});
  }

  const auto track_start = std::chrono::steady_clock::now();
  tracker_.apply_detections(image, frame.t, detections, support, candidates);
  tracking_ms_ += ms_since(track_start);

  const auto up = static_cast<float>(1.0 / s);
  for (const auto* list : {&detections, &support})
    for (Detection d : *list) {
      d.box = scaled(d.box, up);
      result.detections.push_back(d);
    }
  result.tracks = tracker_.tracks();
  if (s < 1.0)
    for (Track& t : result.tracks) {
      t.box = scaled(t.box, up);
      t.ellipse.center *= up;
      t.ellipse.axes = {t.ellipse.axes.width * up, t.ellipse.axes.height * up};
      t.velocity *= up;
    }
}

std::vector<int> TrackingStage::region_candidates(long long frame) {
  const auto snapshot = tracker_.snapshot();
  std::map<int, RegionScan> kept;
  std::vector<int> ids;
  for (const auto& s : snapshot.tracks) {
    const int id = s.track.id;
    const auto it = region_scans_.find(id);
    if (it != region_scans_.end()) kept.insert(*it);
    const bool settled = it != region_scans_.end() && s.track.state == TrackState::confirmed && !s.provisional &&
                         s.last_detected_t >= it->second.t;
    if (settled && frame - static_cast<long long>(it->second.frame) < params_.region_detect_settled_interval) continue;
    ids.push_back(id);
  }
  region_scans_ = std::move(kept);
  return ids;
}

int TrackingStage::seed(const Frame& frame, const cv::Rect2f& box) {
  const double s = working_scale(frame.image.cols, params_.working_width);
  if (s >= 1.0) return tracker_.seed(frame.image, frame.t, box);
  cv::Mat image;
  cv::resize(frame.image, image, {}, s, s, cv::INTER_AREA);
  return tracker_.seed(image, frame.t, scaled(box, static_cast<float>(s)));
}

}  // namespace minder::core::track
