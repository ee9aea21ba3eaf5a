#include <minder/hardware/sonar.hpp>

#include <cmath>

namespace minder::hw {
namespace {
double wrap_deg(double a) {
  a = std::fmod(a, 360.0);
  if (a <= -180.0) a += 360.0;
  if (a > 180.0) a -= 360.0;
  return a;
}
}  // namespace

double SonarSectors::sector_bearing_deg(std::size_t k) { return wrap_deg(static_cast<double>(k) * kSectorWidthDeg); }

std::array<std::optional<double>, kSectorCount> sonar_sectors(
    const std::array<std::optional<double>, kSonarCount>& ranges_m, const SonarGeometry& g) {
  std::array<std::optional<double>, kSectorCount> out{};
  for (std::size_t i = 0; i < kSonarCount; ++i) {
    const auto& r = ranges_m[i];
    if (!r || *r < g.min_range_m || *r > g.max_range_m) continue;
    const double bearing = g.first_bearing_deg + g.spacing_deg * static_cast<double>(i);
    for (std::size_t k = 0; k < kSectorCount; ++k) {
      if (std::abs(wrap_deg(SonarSectors::sector_bearing_deg(k) - bearing)) > g.beam_half_width_deg) continue;
      if (!out[k] || *r < *out[k]) out[k] = *r;
    }
  }
  return out;
}

}  // namespace minder::hw
