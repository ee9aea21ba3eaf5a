// The default controller's head axis: the low-pass on the target position, the hysteresis dead
// band, the head's slowest speed, the minimum dwell before a reversal; and the whole controller
// keeping its head steady on a jittering face.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include <minder/core/control/controller.hpp>
#include <minder/core/control/head_axis.hpp>

namespace c = minder::core::control;

namespace {

int sign_changes(const std::vector<double>& v) {
  int sign = 0, n = 0;
  for (double x : v) {
    const int s = x > 0 ? 1 : x < 0 ? -1 : 0;
    if (s == 0) continue;
    if (sign != 0 && s != sign) ++n;
    sign = s;
  }
  return n;
}

}  // namespace

TEST(HeadAxisPd, FilterKeepsBoxJitterOutOfTheDerivative) {
  // Active (error beyond the exit band), then ±1° of jitter around 14° at 20 fps.
  const auto swing = [](double filter_s) {
    c::HeadAxisParams p;
    p.filter_s = filter_s;
    c::HeadAxisPd axis;
    double lo = 1e9, hi = -1e9;
    for (int i = 0; i < 40; ++i) {
      const double out = axis.step(14.0 + (i % 2 ? 1.0 : -1.0), i ? 0.05 : 0.0, p);
      if (i >= 20) lo = std::min(lo, out), hi = std::max(hi, out);
    }
    return hi - lo;
  };
  const double raw = swing(0.0), filtered = swing(0.15);
  EXPECT_GT(raw, 10.0);  // kd 0.15 × 40°/s of apparent error rate, plus kp × 2°
  EXPECT_LT(filtered, raw / 3.0);
}

TEST(HeadAxisPd, DeadBandHasHysteresisOnTheFilteredError) {
  c::HeadAxisParams p;
  c::HeadAxisPd axis;
  EXPECT_DOUBLE_EQ(axis.step(10.0, 0.0, p), 0.0);  // inside the exit band (12°): still
  // One frame at 14° moves the filtered error only part of the way: still still.
  EXPECT_DOUBLE_EQ(axis.step(14.0, 0.05, p), 0.0);
  double out = 0.0;
  for (int i = 2; i < 12; ++i) out = axis.step(14.0, 0.05, p);  // held: now beyond, moving right
  EXPECT_GT(out, 0.0);
  for (int i = 0; i < 3; ++i) out = axis.step(9.0, 0.05, p);  // back between the bands: keeps moving
  EXPECT_GT(out, 0.0);
  for (int i = 0; i < 20; ++i) out = axis.step(3.0, 0.05, p);  // inside the band (6°): stops
  EXPECT_DOUBLE_EQ(out, 0.0);
  ASSERT_TRUE(axis.filtered());
  EXPECT_NEAR(*axis.filtered(), 3.0, 0.1);
}

TEST(HeadSpeedGate, DropsSpeedsBelowTheSlowestStep) {
  c::HeadSpeedGate gate;
  const c::HeadSpeedGateParams p{3.3, 0.5};
  EXPECT_DOUBLE_EQ(gate.step(3.0, 0.0, p), 0.0);
  EXPECT_DOUBLE_EQ(gate.step(-3.2, 0.05, p), 0.0);
  EXPECT_DOUBLE_EQ(gate.step(3.3, 0.1, p), 3.3);
  EXPECT_DOUBLE_EQ(gate.step(0.0, 0.15, p), 0.0);
}

TEST(HeadSpeedGate, HoldsADirectionBeforeReversing) {
  c::HeadSpeedGate gate;
  const c::HeadSpeedGateParams p{1.0, 0.5};
  EXPECT_DOUBLE_EQ(gate.step(5.0, 0.0, p), 5.0);    // right from t = 0
  EXPECT_DOUBLE_EQ(gate.step(-5.0, 0.2, p), 0.0);   // too soon to go left: hold still
  EXPECT_DOUBLE_EQ(gate.step(0.0, 0.3, p), 0.0);    // a pause does not end the direction ...
  EXPECT_DOUBLE_EQ(gate.step(5.0, 0.35, p), 5.0);   // ... right again is the same direction
  EXPECT_DOUBLE_EQ(gate.step(-5.0, 0.45, p), 0.0);  // dwell still counts from t = 0
  EXPECT_DOUBLE_EQ(gate.step(-5.0, 0.5, p), -5.0);  // held long enough: reverses
  EXPECT_DOUBLE_EQ(gate.step(5.0, 0.7, p), 0.0);    // and now left is held from t = 0.5
  gate.reset();
  EXPECT_DOUBLE_EQ(gate.step(5.0, 0.75, p), 5.0);   // a reset (new target, stop) forgets it
}

TEST(DefaultController, BoxJitterDoesNotReverseTheHead) {
  // As measured on the simulated robot: the master's face off to the right, the head already
  // panned right, the box jittering by ±3 px (the fused detector on a 35 px face). The body
  // turns right and the moving head compensates, so the head's PD and the compensation nearly
  // cancel: without the filter, the slowest-step floor and the dwell, the small sum flips sign
  // with the jitter. (13° off centre, the head at 14°: kp·13 ≈ body_kp·(13 + 14).)
  c::ControllerParams measured;
  measured.body_kp = 1.2;  // the body gain of the measurement, which makes the two nearly cancel
  c::ControllerParams raw = measured;
  raw.target_filter_s = 0.0, raw.min_pan_dps = raw.min_tilt_dps = 0.0, raw.reverse_dwell_s = 0.0;
  const double x13 = 160.0 + 160.0 / std::tan(raw.hfov_deg / 2 * std::numbers::pi / 180.0) * std::tan(13.0 * std::numbers::pi / 180.0);
  const auto pan_reversals = [x13](const c::ControllerParams& p) {
    auto ctl = c::make_controller(p);
    std::vector<double> pan;
    for (int i = 0; i < 200; ++i) {  // 10 s at 20 fps
      const double jitter = (i * 7919 % 7) - 3.0;  // deterministic, within ±3 px
      c::ControlInput in;
      in.t = i * 0.05;
      in.pan_deg = 14.0;
      in.target = c::TargetView{x13 + jitter, 120.0 + jitter, 320, 240, 90.0};
      pan.push_back(ctl->step(in).pan_dps);
    }
    return sign_changes(pan);
  };
  const int hunting = pan_reversals(raw), steady = pan_reversals(measured);
  EXPECT_GE(hunting, 10);
  EXPECT_EQ(steady, 0);
}
