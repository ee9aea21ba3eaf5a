#include <minder/core/people/free_space.hpp>

#include <cmath>

namespace minder::core::people {

FreeSpaceMemory::FreeSpaceMemory(FreeSpaceParams params) : params_(params) {}

void FreeSpaceMemory::add(const PlanarScan& scan, const Pose2& sensor) {
  while (!scans_.empty() && scan.t_s - scans_.front().t_s > params_.memory_s) scans_.pop_front();
  // A stamp a rounding error short of the spacing still counts as spaced.
  constexpr double kStampTolerance_s = 1e-6;
  if (!scans_.empty() && scan.t_s - scans_.back().t_s < params_.keep_every_s - kStampTolerance_s) return;
  Remembered r{scan.t_s, sensor, scan.angle_min_rad, scan.angle_increment_rad, {}};
  r.ranges_m.reserve(scan.ranges_m.size());
  for (const auto& range : scan.ranges_m) r.ranges_m.push_back(range.value_or(0.0f));
  scans_.push_back(std::move(r));
}

int FreeSpaceMemory::seen_through(const Eigen::Vector2d& place) const {
  int n = 0;
  for (const auto& r : scans_) n += passes(r, place);
  return n;
}

bool FreeSpaceMemory::passes(const Remembered& r, const Eigen::Vector2d& place) const {
  const Eigen::Vector2d p = r.sensor.to_sensor(place);
  const double range = p.norm();
  // From closer than the lateral band the band spans most of the view: no clear ray to ask.
  if (range <= 2.0 * params_.lateral_m || r.angle_increment_rad <= 0.0) return false;
  const double bearing = std::atan2(p.y(), p.x());
  const double half = std::asin(params_.lateral_m / range);
  const double first = std::ceil((bearing - half - r.angle_min_rad) / r.angle_increment_rad);
  const double last = std::floor((bearing + half - r.angle_min_rad) / r.angle_increment_rad);
  const double beams = static_cast<double>(r.ranges_m.size());
  if (first < 0.0 || last >= beams || last < first) return false;  // not all in view
  const float needed = static_cast<float>(range + params_.margin_m);
  for (auto i = static_cast<std::size_t>(first); i <= static_cast<std::size_t>(last); ++i)
    if (!(r.ranges_m[i] > needed)) return false;
  return true;
}

}  // namespace minder::core::people
