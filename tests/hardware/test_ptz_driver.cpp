// The VISCA driver against the VISCA simulator, through a real pty.
#include <gtest/gtest.h>

#include <cmath>

#include <minder/hardware/ptz.hpp>
#include <minder/hardware/serial_byte_port.hpp>
#include <minder/hardware/sim/visca_device.hpp>

#include "support/hw_wait.hpp"

namespace minder::hw {
namespace {

using test::eventually;

const LinkParams kFastLink = test::fast_link();

// Simulated time runs 8× faster than real time so motions finish quickly.
sim::SimHostParams fast_host() {
  sim::SimHostParams h;
  h.clock = sim::steady_clock(8.0);
  return h;
}

struct Rig {
  explicit Rig(PtzModel model = PtzModel::evi_d30, sim::SimHostParams host = fast_host())
      : sim({model, 1}, std::move(host)) {
    ViscaParams p;
    p.model = model;
    p.poll_period = std::chrono::milliseconds(20);
    p.reply_timeout = std::chrono::milliseconds(500);
    ptz = make_visca_ptz(io.executor(), serial_port_opener(sim.path(), 9600), sim.path(), p, kFastLink);
    ptz->start();
  }
  ~Rig() { ptz->stop().wait(); }
  sim::HeadState head() {
    return sim.with([](sim::ViscaDevice& d) { return d.state(); });
  }
  bool connected() const { return ptz->link_state().status == LinkStatus::connected; }

  test::IoThread io;
  sim::ViscaSim sim;
  std::shared_ptr<PtzDriver> ptz;
};

TEST(ViscaPtz, HandshakeThenAbsoluteMoveIsReachedAndPublished) {
  Rig rig;
  ASSERT_TRUE(eventually([&] { return rig.connected(); }));
  rig.ptz->move_to(30.0, -10.0);
  ASSERT_TRUE(eventually([&] {
    const auto s = rig.ptz->status();
    return s.pan_deg && std::abs(*s.pan_deg - 30.0) < 0.2 && s.tilt_deg && std::abs(*s.tilt_deg + 10.0) < 0.2 &&
           !s.moving;
  }));
  const auto head = rig.head();
  EXPECT_NEAR(head.pan_deg, 30.0, 0.12);
  EXPECT_NEAR(head.tilt_deg, -10.0, 0.09);
  EXPECT_EQ(head.busy_sockets, 0U);
  EXPECT_EQ(rig.ptz->status().last_device_error, "");
  EXPECT_EQ(rig.ptz->link_state().counters.device_errors, 0U);
}

TEST(ViscaPtz, LimitsClampTheTargetToTheModelRange) {
  Rig rig;
  ASSERT_TRUE(eventually([&] { return rig.connected(); }));
  rig.ptz->move_to(500.0, 90.0);
  ASSERT_TRUE(eventually([&] {
    const auto h = rig.head();
    return std::abs(h.pan_deg - 100.0) < 0.2 && std::abs(h.tilt_deg - 25.0) < 0.2;
  }));
  EXPECT_EQ(rig.ptz->link_state().counters.device_errors, 0U);
}

TEST(ViscaPtz, DriveMovesAtTheModelSpeedAndStopHalts) {
  Rig rig;
  ASSERT_TRUE(eventually([&] { return rig.connected(); }));
  rig.ptz->drive(-20.0, 10.0);
  ASSERT_TRUE(eventually([&] { return rig.head().pan_dps < 0.0; }));
  const auto h = rig.head();
  // Quantised to the speed table: nearest pan step to 20 °/s, nearest tilt step to 10 °/s.
  EXPECT_NEAR(h.pan_dps, -pan_speed_dps(model_spec(PtzModel::evi_d30), pan_speed_step(model_spec(PtzModel::evi_d30), 20.0)), 1e-9);
  EXPECT_NEAR(h.tilt_dps, 10.0, 1e-9);
  EXPECT_LT(rig.ptz->status().drive_pan_dps, 0.0);
  rig.ptz->drive(0.0, 0.0);
  ASSERT_TRUE(eventually([&] {
    const auto s = rig.head();
    return s.pan_dps == 0.0 && s.tilt_dps == 0.0;
  }));
}

TEST(ViscaPtz, DriveDuringAnAbsoluteMoveCancelsTheMoveFirst) {
  // Slow clock: the absolute move is still running when the drive arrives.
  sim::SimHostParams slow;
  slow.clock = sim::steady_clock(0.05);
  Rig rig(PtzModel::evi_d30, slow);
  ASSERT_TRUE(eventually([&] { return rig.connected(); }));
  rig.ptz->move_to(-90.0, 0.0);
  ASSERT_TRUE(eventually([&] { return rig.head().busy_sockets == 1; }));
  rig.ptz->zoom_to(1.0);  // occupies the second socket meanwhile
  ASSERT_TRUE(eventually([&] { return rig.head().busy_sockets == 2; }));
  rig.ptz->drive(15.0, 0.0);
  ASSERT_TRUE(eventually([&] { return rig.head().pan_dps > 0.0; }));
  EXPECT_EQ(rig.ptz->link_state().counters.device_errors, 0U);  // no "not executable" / "buffer full"
  rig.ptz->stop_motion();
  ASSERT_TRUE(eventually([&] {
    const auto h = rig.head();
    return h.pan_dps == 0.0 && h.busy_sockets == 0;
  }));
}

TEST(ViscaPtz, HomeAndZoomCompleteInterleavedWithInquiries) {
  Rig rig;
  ASSERT_TRUE(eventually([&] { return rig.connected(); }));
  rig.ptz->move_to(20.0, 5.0);
  rig.ptz->zoom_to(0.5);
  ASSERT_TRUE(eventually([&] {
    const auto s = rig.ptz->status();
    return s.zoom && std::abs(*s.zoom - 0.5) < 0.01 && s.pan_deg && std::abs(*s.pan_deg - 20.0) < 0.2;
  }));
  rig.ptz->home();
  ASSERT_TRUE(eventually([&] {
    const auto s = rig.ptz->status();
    return s.pan_deg && std::abs(*s.pan_deg) < 0.2 && s.tilt_deg && std::abs(*s.tilt_deg) < 0.1 && !s.moving;
  }));
}

TEST(ViscaPtz, ZoomOnlyBlockCameraRefusesPanTiltLocally) {
  Rig rig(PtzModel::fcb_ex480c);
  ASSERT_TRUE(eventually([&] { return rig.connected(); }));
  rig.ptz->move_to(10.0, 0.0);
  rig.ptz->zoom_to(1.0);
  ASSERT_TRUE(eventually([&] {
    const auto s = rig.ptz->status();
    return s.zoom_raw && *s.zoom_raw == model_spec(PtzModel::fcb_ex480c).zoom_max;
  }));
  const auto s = rig.ptz->status();
  EXPECT_FALSE(s.pan_tilt);
  EXPECT_FALSE(s.pan_deg);
  EXPECT_EQ(s.last_device_error, "model has no pan/tilt");
  EXPECT_EQ(rig.head().errors_sent, 0U);  // nothing category-06 reached the camera
}

TEST(ViscaPtz, UnplugReconnectsAndCommandsFlowAgain) {
  Rig rig;
  ASSERT_TRUE(eventually([&] { return rig.connected(); }));
  rig.ptz->drive(30.0, 0.0);
  ASSERT_TRUE(eventually([&] { return rig.head().pan_dps > 0.0; }));
  rig.sim.unplug();
  ASSERT_TRUE(eventually([&] { return rig.ptz->link_state().status == LinkStatus::reconnecting; }));
  EXPECT_EQ(rig.ptz->status().drive_pan_dps, 0.0);  // lost link: the commanded drive is dropped
  rig.sim.replug();
  ASSERT_TRUE(eventually([&] { return rig.connected(); }));
  const auto link = rig.ptz->link_state();
  EXPECT_GE(link.counters.reconnects, 1U);
  EXPECT_GE(link.counters.errors, 1U);
  rig.ptz->move_to(-15.0, 0.0);
  ASSERT_TRUE(eventually([&] { return std::abs(rig.head().pan_deg + 15.0) < 0.2; }));
}

TEST(ViscaPtz, SilentCameraFailsTheLinkWithAReason) {
  Rig rig;
  ASSERT_TRUE(eventually([&] { return rig.connected(); }));
  rig.sim.set_muted(true);
  ASSERT_TRUE(eventually([&] { return rig.ptz->link_state().status == LinkStatus::error; }));
  const auto link = rig.ptz->link_state();
  EXPECT_FALSE(link.reason.empty());
  EXPECT_GE(link.counters.timeouts, 1U);
  rig.sim.set_muted(false);
  ASSERT_TRUE(eventually([&] { return rig.connected(); }));
}

}  // namespace
}  // namespace minder::hw
