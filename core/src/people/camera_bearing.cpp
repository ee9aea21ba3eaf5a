#include <minder/core/people/camera_bearing.hpp>

#include <minder/core/control/controller.hpp>

#include <cmath>
#include <numbers>

namespace minder::core::people {

double camera_bearing_deg(double column_px, int frame_width, double hfov_deg, double pan_deg) {
  // Image right and pan right are clockwise: negative bearings.
  return -(pan_deg + control::pixel_to_angle_deg(column_px, frame_width, hfov_deg));
}

double camera_range_m(double width_px, int frame_width, double hfov_deg, double object_width_m) {
  if (width_px <= 0.0 || frame_width <= 0) return 0.0;
  const double focal_px = frame_width / 2.0 / std::tan(hfov_deg / 2.0 * std::numbers::pi / 180.0);
  return object_width_m * focal_px / width_px;
}

}  // namespace minder::core::people
