// Box conventions of a tracked face, each a box placed relative to the detector's (dlib's square)
// box: its centre `offset_x`, `offset_y` detector widths from the detector box's centre, its size
// `width` x `height` detector widths. Three are in use (MultiFaceTracker):
// - kJawEllipse, the face ellipse (Fahn & Wang's state: centre, axes): derived from the dlib_faces
//   set (the fused detector's boxes are dlib's, so its ground-truth boxes share the detector's
//   convention) as an upright ellipse least-squares fitted to the 17 jaw landmarks (iBUG 0-16)
//   of each of its 42 fitted faces, in units of that face's box, median over the faces. No
//   tracking ground truth is used. Track::ellipse is this ellipse; face_region() its box, the
//   region that landmark fitting, recognition crops and enrolment samples use.
// - the followed region (TrackerParams::follow_box, default kJawEllipse scaled by 1.25): what the
//   per-face tracker's cues and correlation filter see, what detections are associated in.
// - the reported box (TrackerParams::face_box, FaceBoxParams' defaults): Track::box, the system's
//   one box convention (API, control, evaluation). A head box looser than the face: chosen by
//   measuring on the two tracking sequences (FaceOcc2's OTB boxes, David's MIL boxes; see
//   docs/perception.md), not derived from landmarks.
// The detection stage's own boxes are not changed. Pure functions; thread-safe.
#pragma once

#include <minder/core/types.hpp>

#include <opencv2/core.hpp>

namespace minder::core::track {

struct FaceBoxParams {
  double offset_x = -0.03;  // box centre right of the detector box's centre, in its widths
  double offset_y = -0.03;  // box centre below the detector box's centre, in its widths
  double width = 1.2;       // in detector widths
  double height = 1.4;      // in detector widths

  bool operator==(const FaceBoxParams&) const = default;
};

// The jaw-landmark face ellipse of the dlib_faces (test_core_track_face_box re-derives it).
inline constexpr FaceBoxParams kJawEllipse{0.027, 0.003, 0.916, 1.045};

// The box in convention `p` for the detector box `detection`.
[[nodiscard]] cv::Rect2f face_box_of(const cv::Rect2f& detection, const FaceBoxParams& p);

// The detector's (square) box for a box `box` in convention `p`: the inverse of face_box_of.
[[nodiscard]] cv::Rect2f detector_box_of(const cv::Rect2f& box, const FaceBoxParams& p);

// `box`, given in convention `from`, in convention `to` (through the detector box).
[[nodiscard]] cv::Rect2f convert_box(const cv::Rect2f& box, const FaceBoxParams& from, const FaceBoxParams& to);

// The detector's box width for a box `face` in convention `p`: a region scan asks the detector
// for faces of about this size.
[[nodiscard]] double detector_width_of(const cv::Rect2f& face, const FaceBoxParams& p);

// The box of a track's face ellipse (kJawEllipse): the face itself, tighter than Track::box.
[[nodiscard]] cv::Rect2f face_region(const Track& track);

}  // namespace minder::core::track
