#include <minder/core/people/camera_bearing.hpp>

#include <minder/core/control/controller.hpp>

namespace minder::core::people {

double camera_bearing_deg(double column_px, int frame_width, double hfov_deg, double pan_deg) {
  // Image right and pan right are clockwise: negative bearings.
  return -(pan_deg + control::pixel_to_angle_deg(column_px, frame_width, hfov_deg));
}

}  // namespace minder::core::people
