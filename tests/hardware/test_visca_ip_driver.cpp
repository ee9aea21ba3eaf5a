// The unchanged VISCA driver over the network: VISCA over IP (UDP) and raw TCP, against the
// simulated network camera on 127.0.0.1, through real sockets — with lost, duplicated and
// reordered datagrams, the camera going away and coming back, and the safety stop.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>

#include <minder/hardware/devices.hpp>
#include <minder/hardware/ptz.hpp>
#include <minder/hardware/sim/visca_ip_sim.hpp>
#include <minder/hardware/visca_ip_port.hpp>

#include "support/hw_wait.hpp"

namespace minder::hw {
namespace {

using test::eventually;
using namespace std::chrono_literals;

sim::DatagramFaults faults(double drop_in, double drop_out, double duplicate, double reorder, std::uint64_t seed) {
  sim::DatagramFaults f;
  f.drop_in = drop_in;
  f.drop_out = drop_out;
  f.duplicate = duplicate;
  f.reorder = reorder;
  f.seed = seed;
  return f;
}

sim::ViscaIpSimParams camera_params(sim::IpTransport transport, sim::DatagramFaults faults = {}) {
  sim::ViscaIpSimParams p;
  p.transport = transport;
  p.faults = faults;
  p.clock = sim::steady_clock(8.0);  // motions finish quickly
  return p;
}

struct Rig {
  explicit Rig(sim::IpTransport transport = sim::IpTransport::udp, sim::DatagramFaults faults = {},
               unsigned max_retransmits = 3)
      : camera({PtzModel::evi_d30, 1}, camera_params(transport, faults)) {
    ViscaParams p;
    p.poll_period = 20ms;
    p.reply_timeout = 1000ms;
    p.daisy_chain = false;
    ViscaIpParams ip;
    ip.retransmit_timeout = 40ms;
    ip.max_retransmits = max_retransmits;
    auto opener = transport == sim::IpTransport::udp ? visca_udp_opener("127.0.0.1", camera.port(), ip)
                                                     : tcp_opener("127.0.0.1", camera.port(), 500ms);
    ptz = make_visca_ptz(io.executor(), std::move(opener), "camera", p, test::fast_link());
    ptz->set_safety_hook([this](const std::string&) { ++safety_stops; });
    ptz->start();
  }
  ~Rig() { ptz->stop().wait(); }
  sim::HeadState head() {
    return camera.with([](sim::ViscaDevice& d) { return d.state(); });
  }
  bool connected() const { return ptz->link_state().status == LinkStatus::connected; }
  // The polled position is at (pan, tilt) and the move's socket is free again — by its completion,
  // or, when the network lost that, by the polls seeing the head at rest on the target.
  bool reached(double pan, double tilt) const {
    const auto s = ptz->status();
    return s.pan_deg && std::abs(*s.pan_deg - pan) < 0.2 && s.tilt_deg && std::abs(*s.tilt_deg - tilt) < 0.2 &&
           !s.moving && s.busy_sockets == 0;
  }
  // A workout of every kind of exchange: absolute moves, drives, zoom, home, polls.
  void workout() {
    for (const double pan : {30.0, -45.0, 10.0}) {
      ptz->move_to(pan, -5.0);
      ASSERT_TRUE(eventually([&] { return reached(pan, -5.0); })) << pan;
    }
    ptz->zoom_to(0.5);
    ptz->drive(20.0, 0.0);
    ASSERT_TRUE(eventually([&] { return head().pan_dps > 0.0; }));
    ptz->drive(0.0, 0.0);
    ASSERT_TRUE(eventually([&] {
      const auto s = ptz->status();
      return head().pan_dps == 0.0 && s.zoom && std::abs(*s.zoom - 0.5) < 0.01;
    }));
    ptz->home();
    ASSERT_TRUE(eventually([&] { return reached(0.0, 0.0); }));
  }

  test::IoThread io;
  sim::ViscaIpSim camera;
  std::shared_ptr<PtzDriver> ptz;
  std::atomic<int> safety_stops{0};
};

TEST(ViscaOverIp, ResetThenCommandsAndInquiriesOverUdp) {
  Rig rig;
  ASSERT_TRUE(eventually([&] { return rig.connected(); }));
  rig.workout();
  const auto link = rig.ptz->link_state();
  EXPECT_EQ(link.counters.device_errors, 0U);
  EXPECT_EQ(link.counters.timeouts, 0U);
  EXPECT_EQ(link.counters.errors, 0U);
  EXPECT_EQ(rig.ptz->status().last_device_error, "");
  const auto c = rig.camera.counters();
  EXPECT_EQ(c.camera.resets, 1U);
  EXPECT_EQ(c.camera.repeats_refused, 0U);
  EXPECT_GT(c.camera.performed, 20U);  // the polls ran too
  EXPECT_NEAR(rig.head().pan_deg, 0.0, 0.12);
  EXPECT_EQ(rig.safety_stops, 0);
}

TEST(ViscaOverIp, LostDatagramsAreRetransmittedUnderTheSameNumber) {
  Rig rig(sim::IpTransport::udp, faults(0.15, 0.15, 0.0, 0.0, 7), 12);
  ASSERT_TRUE(eventually([&] { return rig.connected(); }));
  rig.workout();
  const auto c = rig.camera.counters();
  EXPECT_GT(c.dropped_in, 0U);
  EXPECT_GT(c.dropped_out, 0U);
  // Lost replies came back as repeats the camera refused rather than performing them twice.
  EXPECT_GT(c.camera.repeats_refused, 0U);
  const auto link = rig.ptz->link_state();
  EXPECT_EQ(link.counters.timeouts, 0U);  // the driver never waited out a reply deadline
  EXPECT_EQ(link.counters.errors, 0U);
  EXPECT_EQ(rig.safety_stops, 0);
  // (A move re-sent after its lost ACK may be answered "not executable" while the first one runs:
  // device errors are the camera's honest answers here, not a failure.)
}

TEST(ViscaOverIp, DuplicatedAndReorderedRepliesReachTheDriverOnceInOrder) {
  Rig rig(sim::IpTransport::udp, faults(0.0, 0.0, 0.3, 0.3, 11));
  ASSERT_TRUE(eventually([&] { return rig.connected(); }));
  rig.workout();
  const auto c = rig.camera.counters();
  EXPECT_GT(c.duplicated, 0U);
  EXPECT_GT(c.reordered, 0U);
  // A duplicated ACK or a completion ahead of its ACK would leave a socket marked busy or raise
  // errors; the socket bookkeeping agrees with the head's.
  ASSERT_TRUE(eventually([&] { return rig.ptz->status().busy_sockets == 0 && rig.head().busy_sockets == 0; }));
  const auto link = rig.ptz->link_state();
  EXPECT_EQ(link.counters.device_errors, 0U);
  EXPECT_EQ(link.counters.errors, 0U);
  EXPECT_EQ(rig.ptz->status().last_device_error, "");
}

TEST(ViscaOverIp, AMoveWhoseCompletionIsLostEndsWhenThePollsSeeItOnTarget) {
  auto every_completion_lost = faults(0.0, 0.0, 0.0, 0.0, 1);
  every_completion_lost.drop_completions = 1.0;
  Rig rig(sim::IpTransport::udp, every_completion_lost);
  ASSERT_TRUE(eventually([&] { return rig.connected(); }));
  rig.workout();  // every move, the zoom and home free their sockets all the same
  EXPECT_GT(rig.camera.counters().dropped_out, 0U);
  EXPECT_EQ(rig.ptz->link_state().counters.device_errors, 0U);
}

TEST(ViscaOverIp, TheCameraGoingAwayFailsTheLinkStopsSafelyAndReconnectsWithANewReset) {
  Rig rig;
  ASSERT_TRUE(eventually([&] { return rig.connected(); }));
  rig.ptz->move_to(20.0, 0.0);
  ASSERT_TRUE(eventually([&] { return rig.reached(20.0, 0.0); }));
  rig.camera.unplug();
  ASSERT_TRUE(eventually([&] { return !rig.connected(); }));
  const auto down = rig.ptz->link_state();
  EXPECT_NE(down.reason.find("refused"), std::string::npos) << down.reason;  // ICMP port unreachable
  ASSERT_TRUE(eventually([&] { return rig.safety_stops >= 1; }));
  // While it is away, the failed attempts are open failures: no further safety stops.
  std::this_thread::sleep_for(300ms);
  EXPECT_EQ(rig.safety_stops, 1);
  rig.camera.replug();
  ASSERT_TRUE(eventually([&] { return rig.connected(); }));
  EXPECT_GE(rig.ptz->link_state().counters.reconnects, 1U);
  // The new session started with RESET: numbering from 1 again is accepted, not refused.
  EXPECT_EQ(rig.camera.counters().camera.resets, 2U);
  rig.ptz->move_to(-20.0, 0.0);
  ASSERT_TRUE(eventually([&] { return rig.reached(-20.0, 0.0); }));
  EXPECT_EQ(rig.camera.counters().camera.repeats_refused, 0U);
}

TEST(ViscaOverIp, ASilentCameraTimesOutAfterTheRetransmissions) {
  Rig rig;
  ASSERT_TRUE(eventually([&] { return rig.connected(); }));
  rig.camera.set_muted(true);
  ASSERT_TRUE(eventually([&] { return !rig.connected(); }));
  EXPECT_NE(rig.ptz->link_state().reason.find("timed out"), std::string::npos) << rig.ptz->link_state().reason;
  ASSERT_TRUE(eventually([&] { return rig.safety_stops >= 1; }));
  rig.camera.set_muted(false);
  ASSERT_TRUE(eventually([&] { return rig.connected(); }));
}

TEST(ViscaOverIp, ShutdownHaltsTheHeadOverTheNetwork) {
  Rig rig;
  ASSERT_TRUE(eventually([&] { return rig.connected(); }));
  rig.ptz->drive(-30.0, 10.0);
  ASSERT_TRUE(eventually([&] { return rig.head().pan_dps < 0.0; }));
  rig.ptz->stop().wait();
  const auto h = rig.head();
  EXPECT_EQ(h.pan_dps, 0.0);
  EXPECT_EQ(h.tilt_dps, 0.0);
}

TEST(ViscaOverTcp, TheRawVariantDrivesTheHead) {
  Rig rig(sim::IpTransport::tcp);
  ASSERT_TRUE(eventually([&] { return rig.connected(); }));
  rig.workout();
  EXPECT_EQ(rig.ptz->link_state().counters.device_errors, 0U);
  EXPECT_EQ(rig.camera.counters().connections, 1U);
}

TEST(ViscaOverTcp, TheCameraGoingAwayFailsTheLinkAndItReconnects) {
  Rig rig(sim::IpTransport::tcp);
  ASSERT_TRUE(eventually([&] { return rig.connected(); }));
  rig.camera.unplug();
  ASSERT_TRUE(eventually([&] { return !rig.connected(); }));
  ASSERT_TRUE(eventually([&] { return rig.safety_stops >= 1; }));
  std::this_thread::sleep_for(300ms);
  EXPECT_EQ(rig.safety_stops, 1);  // refused connects are open failures
  EXPECT_NE(rig.ptz->link_state().reason.find("refused"), std::string::npos) << rig.ptz->link_state().reason;
  rig.camera.replug();
  ASSERT_TRUE(eventually([&] { return rig.connected(); }));
  rig.ptz->move_to(15.0, 5.0);
  ASSERT_TRUE(eventually([&] { return rig.reached(15.0, 5.0); }));
  EXPECT_EQ(rig.camera.counters().connections, 2U);
}

TEST(ViscaOverIp, DevicesBuildsTheNetworkPtzFromItsConfigAndHaltsItOnSafeStop) {
  sim::ViscaIpSim camera({PtzModel::evi_d30, 1}, camera_params(sim::IpTransport::udp));
  DevicesConfig c;
  c.ptz = PtzConfig{};
  c.ptz->transport = PtzTransport::udp;
  c.ptz->host = "127.0.0.1";
  c.ptz->net_port = camera.port();
  c.ptz->visca.poll_period = 20ms;
  c.link = test::fast_link();
  test::IoThread io;
  Devices devices(std::move(c));
  devices.start(io.executor());
  ASSERT_TRUE(eventually([&] { return devices.link_state("ptz")->status == LinkStatus::connected; }));
  EXPECT_EQ(devices.link_state("ptz")->port, "udp://127.0.0.1:" + std::to_string(camera.port()));
  const auto head = [&] { return camera.with([](sim::ViscaDevice& d) { return d.state(); }); };
  devices.ptz_drive(25.0, 0.0);
  ASSERT_TRUE(eventually([&] { return head().pan_dps > 0.0; }));
  devices.safe_stop("test");
  ASSERT_TRUE(eventually([&] { return head().pan_dps == 0.0; }));
  // The camera going away is a fault: the safety stop runs.
  camera.unplug();
  ASSERT_TRUE(eventually([&] { return devices.safety().stops_by_reason.size() == 2; }));
  devices.stop();
}

TEST(ViscaOverIp, TheSimDriverServesTheCameraOnALoopbackPort) {
  for (const auto transport : {PtzTransport::udp, PtzTransport::tcp}) {
    DevicesConfig c;
    c.ptz = PtzConfig{};
    c.ptz->driver = "sim";
    c.ptz->transport = transport;
    c.link = test::fast_link();
    test::IoThread io;
    Devices devices(std::move(c));
    ASSERT_NE(devices.ptz_ip_simulator(), nullptr);
    EXPECT_EQ(devices.ptz_simulator(), nullptr);
    devices.start(io.executor());
    ASSERT_TRUE(eventually([&] {
      const auto p = devices.ptz();
      return devices.link_state("ptz")->status == LinkStatus::connected && p && p->pan_deg;
    })) << to_string(transport);
    EXPECT_EQ(devices.link_state("ptz")->port.rfind(std::string(to_string(transport)) + "://127.0.0.1:", 0), 0U);
    devices.stop();
  }
}

}  // namespace
}  // namespace minder::hw
