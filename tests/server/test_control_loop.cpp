// ControlLoop over hw::Devices with every device on its "sim" driver: the follow commands reach
// the simulated wheels and head through the real serial drivers; the e-stop, the perception
// stall, a lost motor link, stale laser data and the bounded manual wheels all end with the
// simulated wheels stopped; manual requests fail with the documented errors; outside auto mode
// the control message reports the manual commands the devices were given.
#include <gtest/gtest.h>

#include <cmath>
#include <thread>
#include <vector>

#include <minder/hardware/devices.hpp>
#include <minder/hardware/sim/laser_devices.hpp>
#include <minder/hardware/sim/servo_device.hpp>
#include <minder/hardware/sim/visca_device.hpp>
#include <minder/server/control/control_loop.hpp>

#include "support/hw_wait.hpp"
#include "support/sim_devices.hpp"

namespace minder::server {
namespace {

using test::eventually;

core::FrameResult frame_with_master(double t, float cx = 160.f) {
  core::FrameResult f;
  f.t = t;
  f.width = 320;
  f.height = 240;
  core::Track tr;
  tr.id = 3;
  tr.box = cv::Rect2f(cx - 20.f, 100.f, 40.f, 40.f);
  tr.state = core::TrackState::confirmed;
  tr.identity.role = core::Role::master;
  f.tracks.push_back(tr);
  return f;
}

struct Rig {
  explicit Rig(ControlParams p = {}) : devices(test::control_test_devices()) {
    devices.start(io.executor());
    EXPECT_TRUE(test::eventually([&] { return test::ready_for_control(devices); }));
    loop = std::make_unique<ControlLoop>(io.executor(), devices, p);
  }
  ~Rig() {
    loop.reset();
    devices.stop();
  }
  double wheel() {
    return devices.servo_simulator()->with(
        [](hw::sim::ServoDevice& d) { return d.state().wheel_speed(0, hw::MotorParams{}.left); });
  }
  bool wheels_stopped() { return std::abs(wheel()) < 1e-6; }
  // Drive toward a master 3 m away (the simulated laser's default wall) until the wheels turn.
  void follow_until_moving() {
    double t = 0.0;
    ASSERT_TRUE(eventually([&] {
      loop->decide(frame_with_master(t += 0.05));
      return wheel() > 0.05;
    }));
  }

  test::IoThread io;
  hw::Devices devices;
  std::unique_ptr<ControlLoop> loop;
};

TEST(ControlLoop, FollowsTheMasterForwardAndReportsIt) {
  Rig r;
  r.follow_until_moving();
  const auto j = r.loop->snapshot();
  EXPECT_EQ(j["type"], "control");
  EXPECT_EQ(j["state"], "following");
  EXPECT_EQ(j["target_track"], 3);
  EXPECT_NEAR(j["distance_cm"].get<double>(), 300.0, 5.0);
  EXPECT_EQ(j["wheels"]["command"], "forward");
  EXPECT_TRUE(r.loop->velocity_bound_mps().has_value());
}

TEST(ControlLoop, StrangersAreNotFollowedUnlessConfigured) {
  Rig r;
  auto f = frame_with_master(0.05);
  f.tracks[0].identity.role = core::Role::stranger;
  for (int i = 1; i <= 20; ++i) {
    f.t = 0.05 * i;
    r.loop->decide(f);
  }
  EXPECT_EQ(r.loop->snapshot()["state"], "acquiring");
  EXPECT_TRUE(r.wheels_stopped());
  r.loop->set_target_track(3);  // PUT /api/v1/master
  ASSERT_TRUE(eventually([&] {
    f.t += 0.05;
    r.loop->decide(f);
    return r.wheel() > 0.05;
  }));
}

TEST(ControlLoop, AMasterTrackSeenBeatsOneOnlyPredicted) {
  // Two tracks named master: the tracker's prediction of one that went out of sight (occluded,
  // larger) and one the detector sees now. The robot follows the one it sees.
  Rig r;
  auto f = frame_with_master(0.05, 220.f);
  core::Track predicted = f.tracks[0];
  predicted.id = 4;
  predicted.state = core::TrackState::occluded;
  predicted.box = cv::Rect2f(60.f, 120.f, 60.f, 60.f);
  f.tracks.push_back(predicted);
  r.loop->decide(f);
  EXPECT_EQ(r.loop->snapshot()["target_track"], 3);
  f.tracks.erase(f.tracks.begin());  // with nothing seen, the prediction is not followed: hold
  f.t = 0.1;
  r.loop->decide(f);
  EXPECT_EQ(r.loop->snapshot()["target_track"], nullptr);
  EXPECT_EQ(r.loop->snapshot()["reason"], "holding: master track 4 occluded");
}

TEST(ControlLoop, EStopStopsTheWheelsInEveryState) {
  Rig r;
  r.follow_until_moving();
  r.loop->e_stop();
  EXPECT_TRUE(eventually([&] { return r.wheels_stopped(); }));
  EXPECT_EQ(r.loop->mode(), ControlMode::stopped);
  r.loop->decide(frame_with_master(10.0));
  EXPECT_EQ(r.loop->snapshot()["state"], "idle");
  EXPECT_TRUE(r.wheels_stopped());
  EXPECT_EQ(r.loop->e_stops(), 1u);
}

TEST(ControlLoop, PerceptionStallStops) {
  Rig r;
  r.follow_until_moving();
  // No more frames: the loop's watchdog must stop the robot by itself.
  EXPECT_TRUE(eventually([&] { return r.wheels_stopped(); }));
  EXPECT_EQ(r.devices.safety().last_reason, "perception stall");
  EXPECT_EQ(r.loop->snapshot()["reason"], "perception stall");
}

TEST(ControlLoop, LostMotorLinkStops) {
  Rig r;
  r.follow_until_moving();
  r.devices.servo_simulator()->unplug();
  double t = 100.0;
  EXPECT_TRUE(eventually([&] {
    r.loop->decide(frame_with_master(t += 0.05));
    return r.loop->snapshot()["reason"] == "device lost: motors";
  }));
  EXPECT_EQ(r.loop->snapshot()["state"], "idle");
  r.devices.servo_simulator()->replug();
  EXPECT_TRUE(eventually([&] { return r.devices.link_state("motors")->status == hw::LinkStatus::connected; }));
  EXPECT_TRUE(r.wheels_stopped());  // the controller boots with its servos off; the driver re-sends stop
}

TEST(ControlLoop, StaleLaserMeansNoDriving) {
  Rig r;
  r.follow_until_moving();
  r.devices.scip2_simulator()->set_muted(true);
  double t = 200.0;
  EXPECT_TRUE(eventually([&] {
    r.loop->decide(frame_with_master(t += 0.05));
    return r.loop->snapshot()["reason"] == "stale laser data" && r.wheels_stopped();
  }));
}

TEST(ControlLoop, DecideReturnsTheDecisionOfThatFrame) {
  Rig r;
  auto f = frame_with_master(0.05);
  const auto first = r.loop->decide(f);
  EXPECT_EQ(first["target_track"], 3);
  f.tracks.clear();
  f.t = 0.1;
  const auto second = r.loop->decide(f);  // no face now: this frame's decision, not the last one
  EXPECT_EQ(second["target_track"], nullptr);
  EXPECT_EQ(second, r.loop->snapshot());
}

TEST(ControlLoop, DestructionStopsTheWheels) {
  Rig r;
  r.follow_until_moving();
  r.loop.reset();
  EXPECT_TRUE(eventually([&] { return r.wheels_stopped(); }));
  EXPECT_EQ(r.devices.safety().last_reason, "control loop shutdown");
}

// Requests and snapshots from other threads while frames are decided: the last word is the
// e-stop's, whatever the interleaving (run under TSan, this is also the loop's race check).
TEST(ControlLoop, RequestsFromOtherThreadsWhileDecidingEndStopped) {
  Rig r;
  r.follow_until_moving();
  std::vector<std::thread> callers;
  for (int k = 0; k < 3; ++k)
    callers.emplace_back([&, k] {
      for (int i = 0; i < 100; ++i) {
        if (k == 0) (void)r.loop->set_mode(i % 2 ? "auto" : "manual");
        if (k == 1) (void)r.loop->manual_wheels(0.2, 0.2, std::chrono::milliseconds(100));
        if (k == 2) (void)r.loop->snapshot(), (void)r.loop->velocity_bound_mps(), r.loop->set_target_track(3);
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
      }
    });
  double t = 300.0;
  for (int i = 0; i < 100; ++i) (void)r.loop->decide(frame_with_master(t += 0.05));
  for (auto& c : callers) c.join();
  r.loop->e_stop("test over");
  EXPECT_EQ(r.loop->decide(frame_with_master(t += 0.05))["reason"], "test over");
  EXPECT_TRUE(eventually([&] { return r.wheels_stopped(); }));
  EXPECT_EQ(r.loop->mode(), ControlMode::stopped);
}

TEST(ControlLoop, ManualWheelsRunForTheirDurationOnly) {
  Rig r;
  ASSERT_EQ(r.loop->manual_wheels(0.4, 0.4, std::chrono::milliseconds(200))->status, 409);  // auto mode
  ASSERT_FALSE(r.loop->set_mode("manual"));
  ASSERT_FALSE(r.loop->manual_wheels(0.4, 0.4, std::chrono::milliseconds(400)));
  EXPECT_TRUE(eventually([&] { return r.wheel() > 0.3; }));
  EXPECT_TRUE(eventually([&] { return r.wheels_stopped(); }));
}

TEST(ControlLoop, ManualCommandsAreReportedInTheControlMessage) {
  Rig r;
  ASSERT_FALSE(r.loop->set_mode("manual"));
  ASSERT_FALSE(r.loop->manual_wheels(0.4, 0.4, std::chrono::milliseconds(3000)));
  ASSERT_FALSE(r.loop->manual_ptz({.pan_speed = 20.0, .tilt_speed = {}, .pan_deg = {}, .tilt_deg = {}}));
  double t = 0.0;
  EXPECT_TRUE(eventually([&] {
    r.loop->decide(frame_with_master(t += 0.05));
    const auto m = r.loop->snapshot();
    return m["wheels"]["command"] == "forward" && m["wheels"]["left"] == 0.4 && m["wheels"]["right"] == 0.4 &&
           m["ptz"]["command"] == "right" && m["ptz"]["pan_speed"].get<double>() > 0.0;
  }));
  ASSERT_FALSE(r.loop->manual_wheels(-0.3, 0.3, std::chrono::milliseconds(3000)));
  EXPECT_TRUE(eventually([&] {
    r.loop->decide(frame_with_master(t += 0.05));
    return r.loop->snapshot()["wheels"]["command"] == "left";
  }));
  r.loop->e_stop();
  EXPECT_TRUE(eventually([&] {
    r.loop->decide(frame_with_master(t += 0.05));
    const auto m = r.loop->snapshot();
    return m["mode"] == "stopped" && m["wheels"]["command"] == "stop" && m["ptz"]["command"] == "none" &&
           m["ptz"]["pan_speed"] == 0.0;
  }));
}

TEST(ControlLoop, ManualRequestsAreValidated) {
  Rig r;
  EXPECT_EQ(r.loop->set_mode("dance")->field, "mode");
  ASSERT_FALSE(r.loop->set_mode("manual"));
  EXPECT_EQ(r.loop->manual_wheels(1.5, 0.0, std::chrono::milliseconds(100))->field, "left");
  EXPECT_EQ(r.loop->manual_wheels(0.0, 0.0, std::chrono::milliseconds(999999))->field, "duration_ms");
  EXPECT_EQ(r.loop->manual_ptz({})->status, 400);
  EXPECT_EQ(r.loop->manual_ptz({.pan_speed = 500.0, .tilt_speed = {}, .pan_deg = {}, .tilt_deg = {}})->field, "pan_speed");
  ASSERT_FALSE(r.loop->manual_ptz({.pan_speed = 20.0, .tilt_speed = {}, .pan_deg = {}, .tilt_deg = {}}));
  EXPECT_TRUE(eventually([&] {
    return r.devices.ptz_simulator()->with([](hw::sim::ViscaDevice& d) { return d.state().pan_dps; }) > 0.0;
  }));
  r.loop->e_stop();
  EXPECT_TRUE(eventually([&] {
    return r.devices.ptz_simulator()->with([](hw::sim::ViscaDevice& d) { return d.state().pan_dps; }) == 0.0;
  }));
}

}  // namespace
}  // namespace minder::server
