#include <minder/core/control/velocity_bound.hpp>

namespace minder::core::control {

double velocity_bound_mps(double object_distance_m, double frame_interval_s, const VelocityBoundParams& p) {
  return object_distance_m * p.image_width_m / (p.image_distance_m * frame_interval_s);
}

}  // namespace minder::core::control
