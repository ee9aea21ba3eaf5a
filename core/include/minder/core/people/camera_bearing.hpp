// The bearing from the robot of an image column of the head camera: the column's angle off the
// optical axis (the camera model's horizontal field of view, square pixels) plus the head's pan.
// Degrees, 0 ahead, counter-clockwise (left) positive, as the laser and the person tracks; the
// pan as the PTZ reports it (positive = to the right). Pure; thread-safe.
#pragma once

namespace minder::core::people {

[[nodiscard]] double camera_bearing_deg(double column_px, int frame_width, double hfov_deg, double pan_deg);

// How far from the camera an object `object_width_m` wide is when it spans `width_px` columns
// (pinhole model, the same field of view): metres along the optical axis; 0 for an empty span.
[[nodiscard]] double camera_range_m(double width_px, int frame_width, double hfov_deg, double object_width_m);

}  // namespace minder::core::people
