// One axis (pan or tilt) of the default controller's head: from the target's angular error on
// each frame to a speed the head can carry out without hunting. Two stages, because the pan adds
// the body's rotation compensation between them:
//
// HeadAxisPd — the target's error through a first-order low-pass (time constant `filter_s`; the
//   detector's box jitters by a few pixels on 25–35 px faces, about 1°, which a raw derivative
//   turns into speed flips), then PD on the filtered error, silent inside a hysteresis dead band
//   (starts moving beyond `exit_band_deg`, stops inside `band_deg`).
//
// HeadSpeedGate — what the head is told: a speed below the head's slowest step (`min_dps`; the
//   EVI-D30 cannot pan slower than 3.3°/s, the driver would round a 0.5°/s request up to it) is
//   no motion; and a direction, once started, is held at least `reverse_dwell_s` before the sign
//   may change (the head holds still until then). Zero in between does not end a direction, so
//   +, 0, + is one direction and +, 0, − is a reversal, as FollowMetrics counts them.
//
// Both keep state between frames; steps must come in non-decreasing time. Not thread-safe: one
// owner (the controller).
#pragma once

#include <optional>

namespace minder::core::control {

struct HeadAxisParams {
  double kp = 2.5, kd = 0.15;            // °/s per ° of error, °/s per °/s
  double band_deg = 6.0, exit_band_deg = 12.0;
  double max_dps = 60.0;
  double filter_s = 0.15;                // low-pass time constant; 0 = unfiltered
};

class HeadAxisPd {
 public:
  // `error_deg`: the target's offset on this frame; `dt`: seconds since the last step (0 on the
  // first). Returns the axis speed in °/s, clamped to ±max_dps.
  [[nodiscard]] double step(double error_deg, double dt, const HeadAxisParams& p);
  // The filtered error of the last step (nullopt before the first).
  [[nodiscard]] std::optional<double> filtered() const { return filtered_; }
  // Whether the axis is moving: the error left the exit band and has not come inside the band.
  [[nodiscard]] bool active() const { return active_; }
  void reset();  // a new target: forget the filter, derivative and dead-band state

 private:
  bool active_ = false;
  std::optional<double> filtered_;
};

struct HeadSpeedGateParams {
  double min_dps = 3.3;
  double reverse_dwell_s = 0.5;
};

class HeadSpeedGate {
 public:
  // The speed to send for the wanted `dps` at time `t` (seconds).
  [[nodiscard]] double step(double dps, double t, const HeadSpeedGateParams& p);
  void reset();

 private:
  int sign_ = 0;         // direction of the last motion, 0 before any
  double since_ = 0.0;   // when that direction began
};

}  // namespace minder::core::control
