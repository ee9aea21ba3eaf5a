// The rFLEX sonar driver against the sonar-ring simulator, through a real pty.
#include <gtest/gtest.h>

#include <minder/hardware/serial_byte_port.hpp>
#include <minder/hardware/sim/rflex_device.hpp>
#include <minder/hardware/sonar.hpp>

#include "support/hw_wait.hpp"

namespace minder::hw {
namespace {

using test::eventually;

const LinkParams kFastLink = test::fast_link();

sim::RflexDevice::Params ring() {
  sim::RflexDevice::Params p;
  // Sonar i sees an obstacle at 1 + 0.25·i m; sonar 4 (90° left) sees nothing; sonar 3 reads 0x1B·k counts.
  p.range = [](unsigned i) -> std::optional<double> {
    if (i == 4) return std::nullopt;
    if (i == 3) return 0x1B1B / 1476.0;
    return 1.0 + 0.25 * i;
  };
  p.report_period = std::chrono::milliseconds(10);
  return p;
}

TEST(RflexSonar, ReportsBecomeThirtyTwoSectors) {
  test::IoThread io;
  sim::RflexSim sim(ring());
  auto sonar = make_rflex_sonar(io.executor(), serial_port_opener(sim.path(), 115200), sim.path(), {}, kFastLink);
  sonar->start();
  ASSERT_TRUE(eventually([&] { return sonar->sectors().has_value(); }));
  const auto s = *sonar->sectors();
  ASSERT_TRUE(s.ranges_m[0]);
  EXPECT_NEAR(*s.ranges_m[0], 1.0, 1e-3);
  EXPECT_NEAR(*s.ranges_m[3], 0x1B1B / 1476.0, 1e-3);  // survived 1B stuffing
  EXPECT_FALSE(s.ranges_m[4]);
  EXPECT_NEAR(*s.nearest_m[0], 1.0, 1e-3);
  EXPECT_NEAR(*s.nearest_m[1], 1.0, 1e-3);   // between sonar 0 (1.0) and 1 (1.25)
  EXPECT_NEAR(*s.nearest_m[31], 1.0, 1e-3);  // between sonar 0 and 15 (4.75)
  // Around 90°: sonar 4 is silent, so its own sector is unknown; the neighbours' beams reach the next sectors.
  EXPECT_FALSE(s.nearest_m[8]);
  EXPECT_NEAR(*s.nearest_m[7], 0x1B1B / 1476.0, 1e-3);
  EXPECT_NEAR(*s.nearest_m[9], 2.25, 1e-3);
  EXPECT_EQ(sonar->link_state().status, LinkStatus::connected);
  sonar->stop().wait();
  EXPECT_TRUE(eventually([&] { return !sim.with([](sim::RflexDevice& d) { return d.state().running; }); }));
}

TEST(RflexSonar, UnplugReplugResumesReports) {
  test::IoThread io;
  sim::RflexSim sim(ring());
  auto sonar = make_rflex_sonar(io.executor(), serial_port_opener(sim.path(), 115200), sim.path(), {}, kFastLink);
  sonar->start();
  ASSERT_TRUE(eventually([&] { return sonar->link_state().status == LinkStatus::connected; }));
  sim.unplug();
  ASSERT_TRUE(eventually([&] { return sonar->link_state().status == LinkStatus::reconnecting; }));
  sim.replug();  // powered down with the cable: sonar must be switched on again
  ASSERT_TRUE(eventually([&] { return sonar->link_state().status == LinkStatus::connected; }));
  const auto before = sonar->link_state().counters.messages_in;
  ASSERT_TRUE(eventually([&] { return sonar->link_state().counters.messages_in > before + 3; }));
  sonar->stop().wait();
}

}  // namespace
}  // namespace minder::hw
