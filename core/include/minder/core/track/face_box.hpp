// The system's one box convention for a tracked face: a track's box is the bounding box of its
// face ellipse (paper 1's state: centre, axes w, h), upright and taller than wide, not the
// detector's tight square. face_box_of() maps a detector box onto it: the ellipse centre sits
// `offset_x`, `offset_y` detector widths from the detector box's centre and its axes are
// `width` and `height` detector widths.
// The defaults are derived once from the dlib_faces set (the fused detector's boxes are dlib's,
// so its ground-truth boxes share the detector's convention): an upright ellipse least-squares
// fitted to the 17 jaw landmarks (iBUG 0-16, the face's outline) of each of its 42 fitted faces,
// in units of that face's box, median over the faces (README, Tracking: box convention). No
// tracking ground truth is used. The detection stage's own boxes are not changed.
// Pure functions; thread-safe.
#pragma once

#include <opencv2/core.hpp>

namespace minder::core::track {

struct FaceBoxParams {
  double offset_x = 0.027;  // ellipse centre right of the detector box's centre, in its widths
  double offset_y = 0.003;  // ellipse centre below the detector box's centre, in its widths
  double width = 0.916;     // ellipse width (horizontal axis), in detector widths
  double height = 1.045;    // ellipse height (vertical axis), in detector widths
};

// The face ellipse's bounding box for the detector box `detection`.
[[nodiscard]] cv::Rect2f face_box_of(const cv::Rect2f& detection, const FaceBoxParams& p);

// The detector's box width for a face box `face` (the inverse of face_box_of on the width): a
// region scan asks the detector for faces of about this size.
[[nodiscard]] double detector_width_of(const cv::Rect2f& face, const FaceBoxParams& p);

}  // namespace minder::core::track
