#include <minder/hardware/laser.hpp>

#include <cmath>

namespace minder::hw {

ScanSummary summarize(const LaserScan& scan) {
  ScanSummary s;
  s.count = scan.ranges_m.size();
  s.stamp = scan.stamp;
  if (s.count == 0) return s;
  s.angle_min_deg = scan.angle_min_deg;
  s.angle_max_deg = scan.bearing_deg(s.count - 1);
  for (std::size_t i = 0; i < s.count; ++i) {
    const auto& r = scan.ranges_m[i];
    if (!r) continue;
    ++s.valid;
    if (!s.nearest_m || *r < *s.nearest_m) {
      s.nearest_m = *r;
      s.nearest_bearing_deg = scan.bearing_deg(i);
    }
  }
  return s;
}

std::optional<double> target_distance(const LaserScan& scan, double bearing_deg, double half_window_deg) {
  std::optional<double> best;
  for (std::size_t i = 0; i < scan.ranges_m.size(); ++i) {
    const auto& r = scan.ranges_m[i];
    if (!r || std::abs(scan.bearing_deg(i) - bearing_deg) > half_window_deg) continue;
    if (!best || *r < *best) best = *r;
  }
  return best;
}

}  // namespace minder::hw
