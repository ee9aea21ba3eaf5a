// A short closed-loop run: the simulated room and robot behind hw::Devices' "sim" drivers (laser
// and sonar answering from the world, wheels and head read back from the servo and VISCA
// simulators), the ControlLoop, and perception replaced by the ground-truth projection of the
// master's face. The robot must end within Fahn & Wang's 60–120 cm band and never touch anything.
// Runs in real time (the device simulators do): a few seconds per test.
#include <gtest/gtest.h>

#include <thread>

#include <minder/hardware/devices.hpp>
#include <minder/server/control/control_loop.hpp>
#include <minder/server/sim/sim_robot.hpp>

#include "support/sim_devices.hpp"

namespace minder::server {
namespace {


sim::World room_with_master(double mx, double my) {
  sim::WorldParams wp;
  wp.width_m = 6.0, wp.depth_m = 6.0;
  wp.furniture.push_back({3.6, -2.6, 4.4, -1.8, 0.75});  // a table off to the side
  sim::Person master;
  master.name = "master";
  master.master = true;
  master.x = mx, master.y = my;
  return sim::World(wp, sim::Pose{0.6, 0.0, 0.0}, {master});
}

// Ground-truth "perception": the master's face projected into a 320×240 view.
core::FrameResult observe(const sim::SimRobot& robot, double t) {
  core::FrameResult f;
  f.t = t, f.width = 320, f.height = 240;
  const auto w = robot.world();
  const auto& m = w.people().front();
  const auto p = robot.project(m.x, m.y, m.height_m - 0.12, {});
  if (p && p->inside({})) {
    const float side = static_cast<float>(0.16 * p->pixels_per_m);
    core::Track tr;
    tr.id = 1;
    tr.box = cv::Rect2f(static_cast<float>(p->u) - side / 2, static_cast<float>(p->v) - side / 2, side, side);
    tr.state = core::TrackState::confirmed;
    tr.identity.role = core::Role::master;
    f.tracks.push_back(tr);
  }
  return f;
}

void run_closed_loop(const std::string& method, double mx, double my) {
  test::IoThread io;
  hw::Devices devices(test::all_sim_devices(std::chrono::milliseconds(40)));
  devices.start(io.executor());
  ASSERT_TRUE(test::eventually([&] {
    const auto s = devices.link_states();
    return std::all_of(s.begin(), s.end(), [](const hw::LinkState& l) { return l.status == hw::LinkStatus::connected; });
  }));
  sim::SimRobot robot(room_with_master(mx, my), devices);
  ControlParams p;
  p.controller.method = method;
  {
    ControlLoop loop(io.executor(), devices, p);
    constexpr double kDt = 0.04;
    for (int i = 0; i < 200; ++i) {  // 8 s
      std::this_thread::sleep_for(std::chrono::milliseconds(40));
      robot.step(kDt);
      (void)loop.decide(observe(robot, i * kDt));
    }
    EXPECT_EQ(loop.snapshot()["state"], "following");
  }
  devices.stop();
  const auto w = robot.world();
  const double d = w.distance_to(w.people().front());
  EXPECT_GE(d, 0.6) << method;
  EXPECT_LE(d, 1.2) << method;
  EXPECT_EQ(w.collisions(), 0u);
  EXPECT_LT(std::abs(w.bearing_to(w.people().front())), 20.0);
}

TEST(SimClosedLoop, DefaultControllerEndsInTheBand) { run_closed_loop("default", 3.2, 0.6); }

TEST(SimClosedLoop, PaperRulesEndInTheBand) { run_closed_loop("paper", 3.2, 0.6); }

}  // namespace
}  // namespace minder::server
