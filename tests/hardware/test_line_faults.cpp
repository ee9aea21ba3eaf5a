// Every serial driver against its simulator behind a faulty line (a real pty): a flood of garbage
// is counted as discarded and, once it stops, the next valid frames get through; a device that
// stalls mid-frame is noticed (a timeout, or the link leaves "connected") and, once it talks
// again, the driver is back with fresh data. The bounds are events (bytes seen, frames decoded,
// counters moved), each awaited with a generous limit that only a wedged driver reaches.
#include <gtest/gtest.h>

#include <cmath>

#include <minder/hardware/laser.hpp>
#include <minder/hardware/motors.hpp>
#include <minder/hardware/ptz.hpp>
#include <minder/hardware/serial_byte_port.hpp>
#include <minder/hardware/sim/laser_devices.hpp>
#include <minder/hardware/sim/rflex_device.hpp>
#include <minder/hardware/sim/servo_device.hpp>
#include <minder/hardware/sim/visca_device.hpp>
#include <minder/hardware/sonar.hpp>

#include "support/faulty_line.hpp"
#include "support/hw_wait.hpp"

namespace minder::hw {
namespace {

using test::eventually;
using test::FaultyLine;

constexpr std::size_t kFlood = 20000;             // bytes of garbage
constexpr auto kBound = std::chrono::seconds(30);  // only a wedged driver waits this long

template <class Model>
using FaultySim = sim::Simulator<FaultyLine<Model>>;

// Floods `driver` with garbage and waits until all of it arrived; the discarded count grows by a
// good part of it (garbage may hold a few frames that decode).
template <class Model>
void flood_and_expect_discarded(FaultySim<Model>& sim, Driver& driver, std::uint32_t seed) {
  const auto before = driver.link_state().counters;
  sim.with([&](FaultyLine<Model>& f) { f.flood(kFlood, seed); });
  ASSERT_TRUE(eventually([&] { return driver.link_state().counters.bytes_in >= before.bytes_in + kFlood; }, kBound));
  const auto after = driver.link_state().counters;
  EXPECT_GE(after.discarded_bytes, before.discarded_bytes + kFlood / 10) << "garbage not counted";
}

// Cuts the device's next output in half and stays silent until the driver notices (a timeout,
// a reconnect, or the link leaving "connected"), then lets the device talk again.
template <class Model>
void stall_until_noticed(FaultySim<Model>& sim, Driver& driver) {
  const auto before = driver.link_state().counters;
  sim.with([](FaultyLine<Model>& f) { f.stall_mid_frame(); });
  ASSERT_TRUE(eventually([&] { return sim.with([](FaultyLine<Model>& f) { return f.stalled(); }); }, kBound));
  ASSERT_TRUE(eventually([&] {
    const auto s = driver.link_state();
    return s.counters.timeouts > before.timeouts || s.counters.reconnects > before.reconnects ||
           s.status != LinkStatus::connected;
  }, kBound)) << "a stall mid-frame went unnoticed";
  sim.with([](FaultyLine<Model>& f) { f.release(); });
}

sim::SimHostParams fast_host() {
  sim::SimHostParams h;
  h.clock = sim::steady_clock(8.0);
  return h;
}

TEST(LineFaults, ViscaPtzRecoversFromGarbageAndAStall) {
  test::IoThread io;
  FaultySim<sim::ViscaDevice> sim({PtzModel::evi_d30, 1}, fast_host());
  ViscaParams p;
  p.poll_period = std::chrono::milliseconds(20);
  p.reply_timeout = std::chrono::milliseconds(300);
  auto ptz = make_visca_ptz(io.executor(), serial_port_opener(sim.path(), 9600), sim.path(), p, test::fast_link());
  ptz->start();
  ASSERT_TRUE(eventually([&] { return ptz->status().pan_deg.has_value(); }, kBound));
  flood_and_expect_discarded(sim, *ptz, 21);
  stall_until_noticed(sim, *ptz);
  // The next valid exchange: an absolute move is made and its position read back. The stall's cut
  // frame can cost the driver the timeouts that fail the link (more so on a loaded machine), and
  // a lost link drops what was commanded before it (the head comes back stopped), so the move is
  // given again after each reconnect, as a client of the driver would.
  auto reconnects = ptz->link_state().counters.reconnects;
  ptz->move_to(25.0, 5.0);
  ASSERT_TRUE(eventually([&] {
    if (const auto now = ptz->link_state().counters.reconnects; now != reconnects) {
      reconnects = now;
      ptz->move_to(25.0, 5.0);
    }
    const auto s = ptz->status();
    return s.pan_deg && std::abs(*s.pan_deg - 25.0) < 0.3 && s.tilt_deg && std::abs(*s.tilt_deg - 5.0) < 0.3;
  }, kBound)) << ptz->link_state().reason;
  EXPECT_EQ(ptz->link_state().status, LinkStatus::connected);
  ptz->stop().wait();
}

std::optional<double> wall(double) { return 3.0; }

// `make(executor, opener, label)` builds the driver with default parameters.
template <class Model, class Make>
void laser_recovers(Make make, unsigned baud, std::uint32_t seed) {
  test::IoThread io;
  FaultySim<Model> sim({wall, std::chrono::milliseconds(20)});
  auto laser = make(io.executor(), serial_port_opener(sim.path(), baud), sim.path());
  laser->start();
  ASSERT_TRUE(eventually([&] { return laser->scans_received() >= 2; }, kBound));
  flood_and_expect_discarded(sim, *laser, seed);
  auto scans = laser->scans_received();
  ASSERT_TRUE(eventually([&] { return laser->scans_received() >= scans + 3; }, kBound)) << "no scans after the garbage";
  stall_until_noticed(sim, *laser);
  scans = laser->scans_received();
  ASSERT_TRUE(eventually([&] { return laser->scans_received() >= scans + 3; }, kBound)) << "no scans after the stall";
  const auto scan = laser->last_scan();
  ASSERT_TRUE(scan);
  EXPECT_NEAR(*target_distance(*scan, 0.0), 3.0, 0.01);
  laser->stop().wait();
}

TEST(LineFaults, Scip2LaserRecoversFromGarbageAndAStall) {
  laser_recovers<sim::Scip2Device>(
      [](const auto& ex, PortOpener o, std::string label) { return make_scip2_laser(ex, std::move(o), std::move(label), {}, test::fast_link()); },
      19200, 22);
}

TEST(LineFaults, Lms200LaserRecoversFromGarbageAndAStall) {
  laser_recovers<sim::Lms200Device>(
      [](const auto& ex, PortOpener o, std::string label) { return make_lms200_laser(ex, std::move(o), std::move(label), {}, test::fast_link()); },
      9600, 23);
}

TEST(LineFaults, RflexSonarRecoversFromGarbageAndAStall) {
  test::IoThread io;
  sim::RflexDevice::Params p;
  p.range = [](unsigned) -> std::optional<double> { return 1.5; };
  p.report_period = std::chrono::milliseconds(10);
  FaultySim<sim::RflexDevice> sim(p);
  auto sonar = make_rflex_sonar(io.executor(), serial_port_opener(sim.path(), 115200), sim.path(), {}, test::fast_link());
  sonar->start();
  ASSERT_TRUE(eventually([&] { return sonar->sectors().has_value(); }, kBound));
  flood_and_expect_discarded(sim, *sonar, 24);
  auto reports = sonar->link_state().counters.messages_in;
  ASSERT_TRUE(eventually([&] { return sonar->link_state().counters.messages_in >= reports + 3; }, kBound));
  stall_until_noticed(sim, *sonar);
  reports = sonar->link_state().counters.messages_in;
  ASSERT_TRUE(eventually([&] { return sonar->link_state().counters.messages_in >= reports + 3; }, kBound))
      << "no reports after the stall";
  sonar->stop().wait();
}

TEST(LineFaults, ServoMotorsCountABoardsGarbageAndKeepDriving) {
  test::IoThread io;
  MotorParams p;
  p.left_channel = 2;
  p.right_channel = 5;
  p.max_acceleration = 0.0;
  FaultySim<sim::ServoDevice> sim({p.protocol, p.minissc_us_per_step});
  auto motors = make_servo_motors(io.executor(), serial_port_opener(sim.path(), 9600), sim.path(), p, test::fast_link());
  motors->start();
  const auto pulse = [&](unsigned ch) {
    return sim.with([ch](FaultyLine<sim::ServoDevice>& f) { return f.inner().state().channels[ch].pulse_us; });
  };
  ASSERT_TRUE(eventually([&] { return pulse(p.left_channel).has_value(); }, kBound));
  const auto neutral = *pulse(p.left_channel);
  // A transmit-only device: whatever the board sends is noise, all of it discarded.
  const auto before = motors->link_state().counters.discarded_bytes;
  flood_and_expect_discarded(sim, *motors, 25);
  EXPECT_EQ(motors->link_state().counters.discarded_bytes, before + kFlood);
  motors->set_wheels(0.5, 0.5);
  ASSERT_TRUE(eventually([&] { return pulse(p.left_channel) && std::abs(*pulse(p.left_channel) - neutral) > 10.0; }, kBound))
      << "the wheel command after the garbage never reached the board";
  motors->stop().wait();
}

}  // namespace
}  // namespace minder::hw
