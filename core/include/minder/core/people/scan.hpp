// The planar laser scan as people tracking sees it: bearings and ranges of one sweep and its time,
// independent of the scanner (SCIP 2.0, LMS200, a recorded log) that produced it. Value types.
//
// Frames: the sensor frame has x forward, y left, bearings counter-clockwise from x. The fixed
// (odometry) frame is any frame that does not move with the robot; a Pose2 places the sensor in it.
#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <optional>
#include <vector>

namespace minder::core::people {

struct PlanarScan {
  double t_s = 0.0;                 // time of the sweep, seconds on any monotonic clock
  double angle_min_rad = 0.0;       // bearing of ranges_m[0]
  double angle_increment_rad = 0.0; // between consecutive beams (> 0)
  std::vector<std::optional<float>> ranges_m;  // nullopt = no valid echo

  [[nodiscard]] double bearing_rad(std::size_t i) const {
    return angle_min_rad + angle_increment_rad * static_cast<double>(i);
  }
};

// The sensor's pose in the fixed frame: a point p in the sensor frame is R(yaw) p + (x, y) there.
struct Pose2 {
  double x = 0.0, y = 0.0, yaw = 0.0;

  [[nodiscard]] Eigen::Vector2d to_fixed(const Eigen::Vector2d& sensor) const;
  [[nodiscard]] Eigen::Vector2d to_sensor(const Eigen::Vector2d& fixed) const;
};

}  // namespace minder::core::people
