#include <minder/core/control/head_axis.hpp>

#include <algorithm>
#include <cmath>

namespace minder::core::control {

double HeadAxisPd::step(double error_deg, double dt, const HeadAxisParams& p) {
  const std::optional<double> previous = filtered_;
  if (!filtered_ || p.filter_s <= 0.0) {
    filtered_ = error_deg;
  } else {
    // Exact discretisation of the first-order lag for the frame interval actually elapsed, so a
    // dropped frame weighs the new measurement more.
    const double a = 1.0 - std::exp(-dt / p.filter_s);
    *filtered_ += a * (error_deg - *filtered_);
  }
  const double e = *filtered_;
  if (std::abs(e) > p.exit_band_deg) active_ = true;
  if (std::abs(e) < p.band_deg) active_ = false;
  if (!active_) return 0.0;
  // The derivative of the filtered error: the filter is what keeps it from amplifying jitter.
  const double derivative = (previous && dt > 0.0) ? (e - *previous) / dt : 0.0;
  return std::clamp(p.kp * e + p.kd * derivative, -p.max_dps, p.max_dps);
}

void HeadAxisPd::reset() {
  active_ = false;
  filtered_.reset();
}

double HeadSpeedGate::step(double dps, double t, const HeadSpeedGateParams& p) {
  if (dps == 0.0 || !(std::abs(dps) >= p.min_dps)) return 0.0;  // also NaN
  const int s = dps > 0.0 ? 1 : -1;
  if (s != sign_) {
    if (sign_ != 0 && t - since_ < p.reverse_dwell_s) return 0.0;
    sign_ = s;
    since_ = t;
  }
  return dps;
}

void HeadSpeedGate::reset() {
  sign_ = 0;
  since_ = 0.0;
}

}  // namespace minder::core::control
