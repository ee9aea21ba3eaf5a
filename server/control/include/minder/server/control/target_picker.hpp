// TargetPicker — which track the robot may move toward on a frame, and which face the head should
// look at while no track is the master yet. Part of ControlLoop; separate so its rules can be
// tested on plain FrameResults.
//
// The target is the master's track (or the designated track, or with `follow_nearest` the
// largest face), but only one the robot can trust on this frame:
//  - seen by the detector now: an `occluded` track is only the tracker's prediction, which
//    slides on with its last velocity onto whoever stands there (a master track predicted
//    through a crossing drifts onto the passer-by's face);
//  - for a track named master: its identity evidence agrees. A frame unseen suspends it; so do
//    `max_dissent` results in a row against the master while another face is within
//    `crossing_widths` face widths (a swap at a crossing shows there before the vote turns; a
//    face alone that is briefly not recognised at 30 px is noise, and holding for it would let
//    the master walk out of recognition range). A suspended track is followed again
//    after `reconfirm_votes` agreeing results in a row;
//  - its box moved plausibly since the last frame: a jump of more than `max_box_jump` (centre
//    displacement in face widths, or the log of the width ratio) suspends it too (the tracker's
//    box can jump for a frame onto the face of someone standing behind, still seen and still
//    named master, before recognition disagrees).
// A master track that fails these is `held`: the robot stops and waits rather than guess.
//
// Acquiring: every live face that is not the master gets up to `acquire_look_s` of the head's
// attention (`candidate`: centred, so recognition sees the whole face and not half a face at the
// image edge); after that it is `ruled_out`, and with only such faces in view the search goes on.
//
// Keeps per-track state between frames (frames in non-decreasing time). Not thread-safe: one
// owner (ControlLoop, under its mutex).
#pragma once

#include <map>
#include <optional>

#include <minder/core/types.hpp>

namespace minder::server {

struct TargetPickerParams {
  int max_dissent = 2;          // results in a row against the master that suspend its track
  int reconfirm_votes = 2;      // agreeing results in a row that end a suspension
  double crossing_widths = 2.0; // another face this close, centre to centre in face widths: a swap is possible
  double acquire_look_s = 1.5;  // head time an unnamed face gets before it is ruled out
  double max_box_jump = 0.4;    // larger box moves between frames suspend a master track

  bool operator==(const TargetPickerParams&) const = default;
};

struct TargetChoice {
  std::optional<core::Track> target;     // move toward this one
  std::optional<core::Track> held;       // a master track not trusted on this frame (no target then)
  std::optional<core::Track> candidate;  // no target: the face to look at for its identity
  int faces = 0;                         // live tracks
  int ruled_out = 0;                     // of those, looked at long enough: not the master
};

class TargetPicker {
 public:
  explicit TargetPicker(TargetPickerParams p = {}) : params_(p) {}

  // `designated`: the track set by PUT /api/v1/master (nullopt = the recognised master).
  [[nodiscard]] TargetChoice pick(const core::FrameResult& frame, std::optional<int> designated, bool follow_nearest);
  void reset();  // forget every track (a new run, an e-stop)

 private:
  struct TrackTrust {
    int agreeing = 0;        // latest results in a row for the master
    bool suspended = false;  // unseen or dissenting since it was last trusted
    double looked_s = 0.0;   // head time spent on it as the acquiring candidate
    std::optional<cv::Rect2f> last_box;  // the previous frame's box
  };
  // Updates `trust` with this frame's evidence; whether the track may be followed now.
  [[nodiscard]] bool trusted_master(const core::Track& t, bool crossing, TrackTrust& trust) const;

  TargetPickerParams params_;
  std::map<int, TrackTrust> tracks_;
  std::optional<int> candidate_;  // sticky: the head finishes one face before the next
  std::optional<double> last_t_;
};

}  // namespace minder::server
