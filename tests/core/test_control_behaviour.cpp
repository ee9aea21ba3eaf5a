// The default controller's dead band, body/head coordination and ramps; the paper controller;
// the follow state machine's transitions.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include <minder/core/control/controller.hpp>
#include <minder/core/control/state_machine.hpp>

namespace c = minder::core::control;

namespace {

c::ControlInput at(double t, double x, double y, std::optional<double> d = 90.0, double pan = 0.0) {
  c::ControlInput in;
  in.t = t;
  in.target = c::TargetView{x, y, 320, 240, d};
  in.pan_deg = pan;
  return in;
}

c::StateObservation seen(int faces, std::optional<int> track = std::nullopt) {
  c::StateObservation o;
  o.faces = faces;
  o.target_track = track;
  return o;
}

}  // namespace

TEST(DefaultController, HoldsStillInsideTheDeadBand) {
  auto ctl = c::make_controller({});
  for (int i = 0; i < 20; ++i) {
    const auto out = ctl->step(at(i * 0.05, 160.0 + 15.0, 120.0 - 10.0));  // ~2.5° off centre
    EXPECT_DOUBLE_EQ(out.pan_dps, 0.0);
    EXPECT_DOUBLE_EQ(out.tilt_dps, 0.0);
    EXPECT_EQ(out.wheels, c::WheelCommand::stop);
  }
}

TEST(DefaultController, DeadBandHasHysteresis) {
  c::ControllerParams p;
  p.target_filter_s = 0.0;  // the dead band alone (the filter: test_control_head_axis)
  auto ctl = c::make_controller(p);
  constexpr double kRad = std::numbers::pi / 180.0;
  const double f = 160.0 / std::tan(p.hfov_deg / 2 * kRad);
  // The head turned left as far as the target is right of centre: straight ahead of the body,
  // which therefore does not turn; only the head's dead band acts.
  auto seen = [&](double t, double deg) { return at(t, 160.0 + f * std::tan(deg * kRad), 120, 90.0, -deg); };
  EXPECT_DOUBLE_EQ(ctl->step(seen(0.0, 9.0)).pan_dps, 0.0);    // inside the exit band: still
  EXPECT_GT(ctl->step(seen(0.05, 14.0)).pan_dps, 0.0);         // beyond: moves right
  EXPECT_GT(ctl->step(seen(0.10, 9.0)).pan_dps, 0.0);          // keeps moving ...
  EXPECT_DOUBLE_EQ(ctl->step(seen(0.15, 4.0)).pan_dps, 0.0);   // ... until inside the band
}

TEST(DefaultController, BodyTurnsToRecentreThePanAndTheHeadCompensates) {
  // Closed loop on the kinematics: a target standing 30° to the left, the head turned 30° left
  // onto it, the body straight. The body turns to face the target and the head comes back to
  // centre, always the same way (pan + = right), keeping the face well in view.
  c::ControllerParams p;
  auto ctl = c::make_controller(p);
  constexpr double kRad = std::numbers::pi / 180.0;
  const double f = 160.0 / std::tan(p.hfov_deg / 2 * kRad);
  const double target = 30.0;              // world bearing, CCW +
  double heading = 0.0, pan = -30.0;       // body CCW +, head + = right
  double max_error = 0.0;
  int head_reversals = 0, head_sign = 0;
  bool turned_left = false;
  for (int i = 0; i < 160; ++i) {  // 8 s at 20 fps
    const double ex = heading - pan - target;  // + = right of the image centre
    max_error = std::max(max_error, std::abs(ex));
    const auto out = ctl->step(at(i * 0.05, 160.0 + f * std::tan(ex * kRad), 120.0, 90.0, pan));
    turned_left = turned_left || out.wheels == c::WheelCommand::left;
    const int s = out.pan_dps > 0 ? 1 : out.pan_dps < 0 ? -1 : 0;
    if (s != 0 && head_sign != 0 && s != head_sign) ++head_reversals;
    if (s != 0) head_sign = s;
    const double omega = (out.right - out.left) / 2.0 * p.full_scale_mps / (p.wheel_base_m / 2.0) / kRad;
    heading += omega * 0.05;
    pan += out.pan_dps * 0.05;
  }
  EXPECT_TRUE(turned_left);
  EXPECT_EQ(head_reversals, 0);
  EXPECT_GT(head_sign, 0);                     // the head swung back toward centre
  EXPECT_LT(std::abs(pan), 12.0) << pan;       // from 30°
  EXPECT_GT(heading, 18.0) << heading;         // the body faces the target
  // The face stayed well in view (half-width 24.4°). With the body at 3°/s per ° (was 1.2) it
  // swings to 18.5° before the head catches it, 6° inside the image edge.
  EXPECT_LT(max_error, 19.0) << max_error;
}

TEST(DefaultController, TheBodyKeepsAWalkingTargetInsideTheHeadsDeadBand) {
  // The measured case behind most head reversals on `follow`: the head left 7.6° right of the
  // body by its last move, the master 9° left of the image centre (1.4° from the body's axis)
  // and walking further left at 5°/s. The body must turn and keep the face inside the head's
  // dead band, so the head never has to move (on the body's bearing alone it did, after ~0.6 s).
  c::ControllerParams p;
  auto ctl = c::make_controller(p);
  constexpr double kRad = std::numbers::pi / 180.0;
  const double f = 160.0 / std::tan(p.hfov_deg / 2 * kRad);
  double heading = 0.0, target = 1.4;  // world bearings, CCW +
  const double pan = 7.6;              // head + = right, and it must stay there
  double max_error = 0.0;
  bool turned_left = false;
  for (int i = 0; i < 60; ++i) {  // 3 s at 20 fps
    const double ex = heading - pan - target;
    max_error = std::max(max_error, std::abs(ex));
    const auto out = ctl->step(at(i * 0.05, 160.0 + f * std::tan(ex * kRad), 120.0, 90.0, pan));
    EXPECT_DOUBLE_EQ(out.pan_dps, 0.0) << "at " << i * 0.05 << " s, image error " << ex;
    turned_left = turned_left || out.wheels == c::WheelCommand::left;
    heading += (out.right - out.left) / 2.0 * p.full_scale_mps / (p.wheel_base_m / 2.0) / kRad * 0.05;
    target += 5.0 * 0.05;
  }
  EXPECT_TRUE(turned_left);
  EXPECT_LT(max_error, p.dead_band_exit_deg) << max_error;
}

TEST(DefaultController, SpeedFollowsDistanceErrorWithinTheAccelerationLimit) {
  c::ControllerParams p;
  auto ctl = c::make_controller(p);
  const auto first = ctl->step(at(0.0, 160, 120, 200.0));
  EXPECT_DOUBLE_EQ(first.left, 0.0);  // no time elapsed: no speed yet
  const auto second = ctl->step(at(0.1, 160, 120, 200.0));
  EXPECT_NEAR(second.left, p.max_linear_accel * 0.1, 1e-9);
  EXPECT_EQ(second.wheels, c::WheelCommand::forward);
  c::ControlOutput out;
  for (int i = 2; i < 40; ++i) out = ctl->step(at(i * 0.1, 160, 120, 200.0));
  EXPECT_NEAR(out.left, p.max_speed, 1e-9);
  auto back = c::make_controller(p);
  for (int i = 0; i < 40; ++i) out = back->step(at(i * 0.1, 160, 120, 40.0));
  EXPECT_EQ(out.wheels, c::WheelCommand::backward);
  auto band = c::make_controller(p);
  for (int i = 0; i < 40; ++i) out = band->step(at(i * 0.1, 160, 120, 95.0));
  EXPECT_EQ(out.wheels, c::WheelCommand::stop);
}

TEST(DefaultController, NoTargetRampsDown) {
  auto ctl = c::make_controller({});
  for (int i = 0; i < 30; ++i) (void)ctl->step(at(i * 0.1, 160, 120, 250.0));
  c::ControlInput none;
  none.t = 3.1;
  const auto out = ctl->step(none);
  EXPECT_GT(out.left, 0.0);  // decelerating, not slamming
  none.t = 5.0;
  EXPECT_DOUBLE_EQ(ctl->step(none).left, 0.0);
}

TEST(PaperController, AppliesTheRules) {
  c::ControllerParams p;
  p.method = "paper";
  auto ctl = c::make_controller(p);
  auto out = ctl->step(at(0, 100, 50, 200.0));
  EXPECT_EQ(out.ptz, c::PtzCommand::up);
  EXPECT_EQ(out.wheels, c::WheelCommand::left);  // turning wins over distance
  out = ctl->step(at(0.05, 160, 190, 200.0));
  EXPECT_EQ(out.ptz, c::PtzCommand::down);
  EXPECT_EQ(out.wheels, c::WheelCommand::forward);
  out = ctl->step(at(0.1, 160, 120, 60.0));
  EXPECT_EQ(out.wheels, c::WheelCommand::backward);
  EXPECT_LT(out.left, 0.0);
  p.method = "bogus";
  EXPECT_THROW((void)c::make_controller(p), std::invalid_argument);
}

TEST(FollowStateMachine, FacesJudgedNotTheMasterKeepTheSearchGoing) {
  c::FollowStateMachine sm;
  c::StateObservation two = seen(2);
  EXPECT_EQ(sm.update(two, 0.0), c::FollowState::acquiring);
  two.ruled_out = 1;
  EXPECT_EQ(sm.update(two, 0.5), c::FollowState::acquiring);  // one still being judged
  two.ruled_out = 2;
  EXPECT_EQ(sm.update(two, 1.0), c::FollowState::searching);
  EXPECT_EQ(sm.reason(), "no face in view is the master");
}

TEST(FollowStateMachine, Transitions) {
  c::StateMachineParams p;
  p.lost_timeout_s = 2.0;
  p.lost_grace_s = 0.3;
  c::FollowStateMachine sm(p);
  EXPECT_EQ(sm.state(), c::FollowState::idle);
  EXPECT_EQ(sm.update(seen(0), 0.0), c::FollowState::searching);
  EXPECT_EQ(sm.update(seen(1), 0.1), c::FollowState::acquiring);
  EXPECT_EQ(sm.update(seen(1, 7), 0.2), c::FollowState::following);
  EXPECT_EQ(sm.target_track(), 7);
  EXPECT_EQ(sm.update(seen(0), 0.3), c::FollowState::following);  // within the grace period
  EXPECT_EQ(sm.update(seen(0), 0.6), c::FollowState::lost);
  EXPECT_EQ(sm.target_track(), 7);
  EXPECT_NE(sm.reason().find("lost"), std::string::npos);
  EXPECT_EQ(sm.update(seen(1, 7), 1.0), c::FollowState::following);
  EXPECT_EQ(sm.update(seen(0), 1.5), c::FollowState::lost);
  EXPECT_EQ(sm.update(seen(0), 3.1), c::FollowState::searching);  // lost timeout
  EXPECT_FALSE(sm.target_track());
  c::StateObservation stopped;
  stopped.auto_mode = false;
  stopped.idle_reason = "e-stop";
  EXPECT_EQ(sm.update(stopped, 3.2), c::FollowState::idle);
  EXPECT_EQ(sm.reason(), "e-stop");
}
