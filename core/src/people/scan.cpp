#include <minder/core/people/scan.hpp>

#include <cmath>

namespace minder::core::people {

Eigen::Vector2d Pose2::to_fixed(const Eigen::Vector2d& p) const {
  const double c = std::cos(yaw), s = std::sin(yaw);
  return {x + c * p.x() - s * p.y(), y + s * p.x() + c * p.y()};
}

Eigen::Vector2d Pose2::to_sensor(const Eigen::Vector2d& p) const {
  const double c = std::cos(yaw), s = std::sin(yaw);
  const double dx = p.x() - x, dy = p.y() - y;
  return {c * dx + s * dy, -s * dx + c * dy};
}

}  // namespace minder::core::people
