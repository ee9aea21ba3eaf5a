#include <minder/hardware/ptz.hpp>

#include <algorithm>
#include <cmath>

namespace minder::hw {

const char* to_string(PtzModel m) { return m == PtzModel::evi_d30 ? "evi-d30" : "fcb-ex480c"; }

std::optional<PtzModel> ptz_model_from_string(std::string_view s) {
  if (s == "evi-d30") return PtzModel::evi_d30;
  if (s == "fcb-ex480c") return PtzModel::fcb_ex480c;
  return std::nullopt;
}

const PtzModelSpec& model_spec(PtzModel m) {
  static const PtzModelSpec kEviD30{};
  static const PtzModelSpec kFcbEx480c = [] {
    PtzModelSpec s;
    // A zoom block: no pan/tilt at all; optical tele end of the 18× module.
    s.pan_tilt = false;
    s.pan_min_deg = s.pan_max_deg = s.tilt_min_deg = s.tilt_max_deg = 0.0;
    s.zoom_max = 0x4000;
    s.zoom_travel_s = 3.0;
    return s;
  }();
  return m == PtzModel::evi_d30 ? kEviD30 : kFcbEx480c;
}

namespace {
double speed_at(double lo, double hi, unsigned top, std::uint8_t step) {
  const unsigned s = std::clamp<unsigned>(step, 1, top);
  return lo + (hi - lo) * (s - 1) / static_cast<double>(top - 1);
}
std::uint8_t step_for(double lo, double hi, unsigned top, double dps) {
  const double s = 1.0 + (std::abs(dps) - lo) / (hi - lo) * (top - 1);
  return static_cast<std::uint8_t>(std::clamp(std::lround(s), 1L, static_cast<long>(top)));
}
}  // namespace

double pan_speed_dps(const PtzModelSpec& s, std::uint8_t step) {
  return speed_at(s.pan_min_dps, s.pan_max_dps, s.max_pan_step, step);
}
double tilt_speed_dps(const PtzModelSpec& s, std::uint8_t step) {
  return speed_at(s.tilt_min_dps, s.tilt_max_dps, s.max_tilt_step, step);
}
std::uint8_t pan_speed_step(const PtzModelSpec& s, double dps) {
  return step_for(s.pan_min_dps, s.pan_max_dps, s.max_pan_step, dps);
}
std::uint8_t tilt_speed_step(const PtzModelSpec& s, double dps) {
  return step_for(s.tilt_min_dps, s.tilt_max_dps, s.max_tilt_step, dps);
}

}  // namespace minder::hw
