#include <minder/server/people/laser_scan.hpp>

#include <numbers>

namespace minder::server {

core::people::PlanarScan to_planar_scan(const hw::LaserScan& scan) {
  constexpr double kRad = std::numbers::pi / 180.0;
  core::people::PlanarScan out;
  out.t_s = std::chrono::duration<double>(scan.stamp.time_since_epoch()).count();
  out.angle_min_rad = scan.angle_min_deg * kRad;
  out.angle_increment_rad = scan.angle_increment_deg * kRad;
  out.ranges_m = scan.ranges_m;
  return out;
}

}  // namespace minder::server
