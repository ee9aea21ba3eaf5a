#include <minder/server/control/person_target.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace minder::server {

MasterPerson master_person(const LaserPersons& persons) {
  MasterPerson out;
  int carriers = 0;
  for (const auto& p : persons) {
    if (!p.person_id || p.role != core::Role::master) continue;
    ++carriers;
    out.person = p;
    if (p.in_doubt) out.choice = PersonChoice::in_doubt;
  }
  if (carriers > 1) out.choice = PersonChoice::in_doubt;
  else if (carriers == 1 && out.choice != PersonChoice::in_doubt) out.choice = PersonChoice::follow;
  return out;
}

core::control::TargetView view_of_bearing(double bearing_deg, double pan_deg, int width, int height, double hfov_deg,
                                          std::optional<double> distance_cm) {
  constexpr double kRad = std::numbers::pi / 180.0, kMaxOffAxisDeg = 80.0;
  // The inverse of pixel_to_angle_deg: bearing = -(pan + angle off the axis), image right positive.
  const double off = std::clamp(-bearing_deg - pan_deg, -kMaxOffAxisDeg, kMaxOffAxisDeg);
  const double half = width / 2.0, focal = half / std::tan(hfov_deg / 2.0 * kRad);
  return {half + focal * std::tan(off * kRad), height / 2.0, width, height, distance_cm};
}

}  // namespace minder::server
