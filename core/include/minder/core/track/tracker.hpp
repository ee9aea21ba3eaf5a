// Multi-face track management: births from confirmed detections, stable ids, the states
// tentative / confirmed / occluded / lost, association by a gated global assignment, a
// plausible-speed gate, occlusion mode between nearby faces, and death after a time unseen.
// Each track follows its face between detections with a TargetTracker (particle filter,
// CAMSHIFT or a correlation filter, by `method`).
//
// Use per frame: regions = search_regions() (or search_slices()); detections = full frame ?
// detector(image) : detector(image, regions); update(image, t, detections). Detections are INPUT, so any source
// (a detector, a test) can drive it. Ids start at 1 and are never reused.
// Box conventions (face_box.hpp): detections are mapped into `follow_box` on association, and
// the per-face tracker, association, gates and search windows all work on that region. Only
// what is reported (tracks(), snapshot().tracks[].track, seed()'s box) is in `face_box`, so the
// reported convention never changes how a face is followed. Track::ellipse is the face ellipse
// (kJawEllipse). Region slices ask the detector for its own box size (detector_width_of).
// Identity: the tracker never writes Track::identity; the recognition stage keeps its per-id
// votes keyed by Track::id, which stays with the face for the track's life.
// Deterministic for a given seed (whatever the thread count: each face has its own random
// numbers). Not thread-safe (one instance on the perception strand); update() steps the faces
// in parallel on OpenCV's pool (parallel_for_each_index).
#pragma once

#include <minder/core/face_detector.hpp>
#include <minder/core/track/camshift.hpp>
#include <minder/core/track/correlation_tracker.hpp>
#include <minder/core/track/face_box.hpp>
#include <minder/core/track/particle_filter.hpp>
#include <minder/core/types.hpp>

#include <cstdint>
#include <memory>
#include <optional>
#include <string_view>
#include <vector>

namespace minder::core::track {

enum class TrackerMethod { pf, camshift, csrt };

[[nodiscard]] std::string_view to_string(TrackerMethod m);
[[nodiscard]] std::optional<TrackerMethod> tracker_method_from_string(std::string_view s);
[[nodiscard]] std::string_view to_string(TrackState s);

// Births from detector candidates (FaceDetector::scan's `candidates`: faces the detector saw
// but could not confirm). An unmatched candidate that overlaps no live track starts a
// provisional track (tentative, `provisional` in the snapshot), which is followed and searched
// like any other. It is confirmed only by persistence: `confirm_hits` sightings (candidates or
// detections associated through the usual speed gate, i.e. plausible motion), each within
// `max_gap_s` of the previous one; a longer gap, or `timeout_s` without confirmation, drops it.
// A detection associated with it makes it an ordinary track. Candidates also correct the live
// tracks no detection corrected on that frame.
struct CandidateBirthParams {
  bool enabled = true;
  int confirm_hits = 4;
  double max_gap_s = 0.2;
  double timeout_s = 1.0;

  bool operator==(const CandidateBirthParams&) const = default;
};

struct TrackerParams {
  TrackerMethod method = TrackerMethod::pf;
  ParticleFilterParams pf;
  CamshiftParams camshift;
  CorrelationParams csrt;
  FaceBoxParams face_box;            // detector box -> reported Track::box (identity: 0, 0, 1, 1)
  FaceBoxParams follow_box{0.027, 0.003, 1.145, 1.306};  // detector box -> followed region (kJawEllipse x 1.25)
  std::uint64_t seed = 1;
  int confirm_hits = 2;              // detections that make a tentative track confirmed
  // A birth from a verified detection (Detection::verified: two independent tests agreed) is a
  // confirmed track at once; an unverified method's births still need confirm_hits detections.
  bool confirm_verified = true;
  double tentative_timeout_s = 0.5;  // a tentative track not confirmed by then is dropped
  double lost_after_s = 0.7;         // unseen this long: state lost (the tracker stops following)
  double max_unseen_s = 3.0;         // unseen this long: the track dies
  // No detection associated this long (the tracker alone saying "seen" does not count): state
  // lost, as if unseen. 0 = off (the tracker's own sightings keep a track alive).
  double max_undetected_s = 0.0;
  double min_detection_score = 0.0;
  // Association gate: centre distance <= width x (gate_widths + max_speed_widths_per_s x time
  // unseen); a face cannot jump across the image between two sightings (Fahn & Wang, 6.3).
  double gate_widths = 0.8;
  double max_speed_widths_per_s = 4.0;
  double appearance_weight = 0.5;    // of (1 - appearance) in the association cost, beside 1 - IoU
  double birth_max_iou = 0.2;        // a detection overlapping a live track more never births
  double occlusion_distance = 1.2;   // centres closer than this x mean width: occlusion mode
  double search_scale = 2.2;         // region-detection window = box scaled by this
  CandidateBirthParams candidates;

  bool operator==(const TrackerParams&) const = default;
};

// A track's full state, for inspection (GET /api/v1/tracks carries `track`).
struct TrackSnapshot {
  Track track;
  TargetSnapshot target;
  double born_t = 0.0;
  double last_seen_t = 0.0;
  double last_detected_t = 0.0;
  int hits = 0;
  bool following = true;  // false = handed back to detection (lost, or CAMSHIFT gave up)
  bool provisional = false;  // born from candidates and not yet confirmed by persistence
};

struct TrackerSnapshot {
  std::vector<TrackSnapshot> tracks;
  int next_id = 1;
  std::uint64_t frames = 0;
};

class MultiFaceTracker {
 public:
  explicit MultiFaceTracker(TrackerParams params);

  // Where the detector should look on the next frame when it does not scan the whole frame:
  // one window per live track (only the tracks in `ids` when given), clipped to `image`.
  [[nodiscard]] std::vector<cv::Rect> search_regions(const cv::Size& image,
                                                     const std::optional<std::vector<int>>& ids = std::nullopt) const;
  // The same windows as detector slices: with `size_ratio` > 0 a window asks only for faces
  // whose detector window is its track's box width / size_ratio .. x size_ratio wide (the face
  // is already there, at about that size); 0 = any size.
  [[nodiscard]] std::vector<ScanSlice> search_slices(const cv::Size& image, const std::optional<std::vector<int>>& ids,
                                                     double size_ratio) const;

  // Advances every track to `image` (time `t` in seconds), then associates `detections` with
  // the tracks and updates births, states and deaths. `support` are detections that may be
  // associated with live tracks like the others but never start a track (a permissive region
  // detector's: trusted where a track already is, not elsewhere). `candidates` (the detector's
  // unconfirmed faces) are associated after both with the tracks left over, and may start
  // provisional tracks (CandidateBirthParams; ignored when not enabled).
  void update(const cv::Mat& image, double t, const std::vector<Detection>& detections,
              const std::vector<Detection>& support = {}, const std::vector<Detection>& candidates = {});
  // update() in its two halves, for a caller that detects while the tracks advance (both read
  // only the image; the search windows must be taken before advance moves the boxes):
  // advance(image, t) then apply_detections(image, t, ...) is update(image, t, ...), exactly.
  void advance(const cv::Mat& image, double t);
  void apply_detections(const cv::Mat& image, double t, const std::vector<Detection>& detections,
                        const std::vector<Detection>& support = {}, const std::vector<Detection>& candidates = {});

  // Starts a confirmed track on `box`, given in the reported convention (`face_box`; the
  // eval's --init gt); returns its id.
  int seed(const cv::Mat& image, double t, const cv::Rect2f& box);

  // Tracks that are not dead, in id order.
  [[nodiscard]] std::vector<Track> tracks() const;
  [[nodiscard]] TrackerSnapshot snapshot() const;
  [[nodiscard]] const TrackerParams& params() const { return params_; }

 private:
  struct Entry {
    Track track;
    std::unique_ptr<TargetTracker> target;
    double born_t = 0.0;
    double last_seen_t = 0.0;
    double last_detected_t = 0.0;
    int hits = 0;
    bool following = true;
    bool visible = true;
    bool occlusion = false;  // another face is near: the next step runs in occlusion mode
    bool provisional = false;  // a candidate birth not yet confirmed (CandidateBirthParams)
  };

  void associate(const cv::Mat& image, double t, const std::vector<Detection>& detections,
                 const std::vector<Detection>& support, const std::vector<Detection>& candidates);
  // Gated global assignment of `dets` (face boxes) to the entries flagged in `open`, and each
  // matched entry corrected; returns which detections were used and clears `open` for the
  // entries matched. `are_detections`: `dets` are the detector's faces, not its candidates (a
  // provisional entry they match becomes ordinary and may use the silence bridge).
  std::vector<bool> match(const cv::Mat& image, double t, const std::vector<Detection>& dets,
                          std::vector<bool>& open, bool are_detections);
  // Whether `box` overlaps a live track too much to be a new face.
  [[nodiscard]] bool overlaps_track(const cv::Rect2f& box, std::size_t entries) const;
  void update_states(double t);
  void update_occlusion();
  Entry& birth(const cv::Mat& image, double t, const cv::Rect2f& box, float score);
  void confirm(Entry& e) const;  // a tentative entry becomes confirmed now
  [[nodiscard]] Track reported(Track track) const;  // the box from follow_box into face_box

  TrackerParams params_;
  std::vector<Entry> entries_;
  int next_id_ = 1;
  std::uint64_t frames_ = 0;
  double t_ = 0.0;
};

}  // namespace minder::core::track
