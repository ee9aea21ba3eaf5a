// A minute's worth of line noise into every driver (through a fake port, as fast as it can be read)
// and a minute of simulated time of noise into every simulator: nothing crashes or wedges, the
// garbage is counted, and valid traffic still gets through afterwards.
#include <gtest/gtest.h>

#include <random>

#include <minder/hardware/laser.hpp>
#include <minder/hardware/motors.hpp>
#include <minder/hardware/ptz.hpp>
#include <minder/hardware/sim/laser_devices.hpp>
#include <minder/hardware/sim/rflex_device.hpp>
#include <minder/hardware/sim/servo_device.hpp>
#include <minder/hardware/sim/visca_device.hpp>
#include <minder/hardware/sonar.hpp>

#include "support/hw_fake_port.hpp"
#include "support/hw_wait.hpp"

namespace minder::hw {
namespace {

using test::eventually;

// Random bytes biased toward each protocol's framing bytes so framers see many near-valid frames.
class Noise {
 public:
  explicit Noise(std::uint32_t seed) : rng_(seed) {}
  Bytes chunk(std::size_t max) {
    std::uniform_int_distribution<std::size_t> len(1, max);
    std::uniform_int_distribution<int> byte(0, 255), pick(0, 3), special(0, static_cast<int>(kSpecial.size()) - 1);
    Bytes b(len(rng_));
    for (auto& x : b) x = static_cast<std::uint8_t>(pick(rng_) == 0 ? kSpecial[static_cast<std::size_t>(special(rng_))] : byte(rng_));
    return b;
  }

 private:
  static constexpr std::array<std::uint8_t, 12> kSpecial{0xFF, 0x90, 0x88, 0x41, 0x51, '\n', '0', 0x02, 0x80, 0x06, 0x1B, 0x03};
  std::mt19937 rng_;
};

// Line rate → bytes in one minute (8N1: 10 bits per byte).
constexpr std::size_t minute_at(unsigned baud) { return baud / 10U * 60U; }

std::shared_ptr<test::FakeLine> noisy_line(std::size_t total, std::uint32_t seed) {
  auto line = std::make_shared<test::FakeLine>();
  auto noise = std::make_shared<Noise>(seed);
  auto sent = std::make_shared<std::size_t>(0);
  line->source = [noise, sent, total] {
    if (*sent >= total) return Bytes{};
    auto b = noise->chunk(std::min<std::size_t>(700, total - *sent));
    *sent += b.size();
    return b;
  };
  return line;
}

void expect_survives(Driver& driver, test::FakeLine& line, std::size_t total) {
  driver.start();
  ASSERT_TRUE(eventually([&] { return driver.link_state().counters.bytes_in >= total; }, std::chrono::seconds(60)));
  const auto s = driver.link_state();
  EXPECT_EQ(s.counters.bytes_in, total);
  EXPECT_GT(s.counters.discarded_bytes, total / 10);
  // Not wedged: the stop handshake completes.
  auto done = driver.stop();
  EXPECT_EQ(done.wait_for(std::chrono::seconds(10)), std::future_status::ready);
  EXPECT_GE(line.opens, 1);
}

TEST(RandomInput, ViscaDriverSurvivesAMinuteOfNoise) {
  test::IoThread io;
  const auto total = minute_at(9600);
  auto line = noisy_line(total, 1);
  auto d = make_visca_ptz(io.executor(), test::fake_opener(line), "fake", {});
  expect_survives(*d, *line, total);
}

TEST(RandomInput, Scip2DriverSurvivesAMinuteOfNoise) {
  test::IoThread io;
  const auto total = minute_at(19200);
  auto line = noisy_line(total, 2);
  auto d = make_scip2_laser(io.executor(), test::fake_opener(line), "fake", {});
  expect_survives(*d, *line, total);
}

TEST(RandomInput, Lms200DriverSurvivesAMinuteOfNoise) {
  test::IoThread io;
  const auto total = minute_at(9600);
  auto line = noisy_line(total, 3);
  auto d = make_lms200_laser(io.executor(), test::fake_opener(line), "fake", {});
  expect_survives(*d, *line, total);
}

TEST(RandomInput, MotorDriverSurvivesAMinuteOfNoise) {
  test::IoThread io;
  const auto total = minute_at(9600);
  auto line = noisy_line(total, 4);
  auto d = make_servo_motors(io.executor(), test::fake_opener(line), "fake", {});
  expect_survives(*d, *line, total);
  EXPECT_EQ(d->link_state().counters.discarded_bytes, total);  // a transmit-only device: all of it is noise
}

TEST(RandomInput, RflexDriverSurvivesAMinuteOfNoise) {
  test::IoThread io;
  const auto total = minute_at(115200);
  auto line = noisy_line(total, 5);
  auto d = make_rflex_sonar(io.executor(), test::fake_opener(line), "fake", {});
  expect_survives(*d, *line, total);
}

TEST(RandomInput, FailingOpensBackOffAndThenConnect) {
  test::IoThread io;
  auto line = std::make_shared<test::FakeLine>();
  line->failing_opens = 3;
  LinkParams fast;
  fast.backoff_initial = std::chrono::milliseconds(1);
  fast.backoff_max = std::chrono::milliseconds(4);
  auto d = make_servo_motors(io.executor(), test::fake_opener(line), "fake", {}, fast);
  d->start();
  ASSERT_TRUE(eventually([&] { return d->link_state().status == LinkStatus::connected; }));
  EXPECT_EQ(line->opens, 4);
  d->stop().wait();
}

// Feeds `model` a minute of simulated time of noise in 10 ms steps, then `probe`.
template <class Model>
Bytes noise_then(Model& model, Bytes probe, std::uint32_t seed, std::size_t bytes_per_step) {
  Noise noise(seed);
  Bytes out;
  sim::SimTime now{0};
  for (int step = 0; step < 6000; ++step) {
    now += std::chrono::milliseconds(10);
    model.receive(noise.chunk(bytes_per_step), now, out);
    model.advance(now, out);
    out.clear();
  }
  now += std::chrono::milliseconds(100);  // a pause, then one valid request
  model.receive(probe, now, out);
  return out;
}

TEST(RandomInput, SimulatorsSurviveAMinuteOfNoiseAndStillAnswer) {
  {
    sim::ViscaDevice d({});
    // A terminator first ends whatever packet the noise left open.
    const Bytes reply = noise_then(d, Bytes{0xFF, 0x88, 0x30, 0x01, 0xFF}, 11, 16);
    ASSERT_GE(reply.size(), 4U);
    EXPECT_EQ(Bytes(reply.end() - 4, reply.end()), (Bytes{0x88, 0x30, 0x02, 0xFF}));
  }
  {
    sim::Scip2Device d({});
    const std::string probe = "\nQT\n";
    const Bytes reply = noise_then(d, Bytes(probe.begin(), probe.end()), 12, 32);
    const std::string text(reply.begin(), reply.end());
    EXPECT_NE(text.find("QT\n00P\n\n"), std::string::npos);
  }
  {
    sim::Lms200Device d({});
    const Bytes reply = noise_then(d, lms200::type_request(), 13, 16);
    lms200::Framer f;
    bool typed = false;
    for (const auto& e : f.feed(reply))
      if (const auto* t = std::get_if<lms200::Telegram>(&e)) typed = typed || t->payload[0] == 0xBA;
    EXPECT_TRUE(typed);
  }
  {
    sim::ServoDevice d({});
    noise_then(d, servo::pololu_absolute(7, 1234.0), 14, 16);
    ASSERT_TRUE(d.state().channels[7].pulse_us);
    EXPECT_DOUBLE_EQ(*d.state().channels[7].pulse_us, 1234.0);
    EXPECT_GT(d.state().discarded, 0U);
  }
  {
    sim::RflexDevice d({});
    const Bytes reply = noise_then(d, rflex::encode(rflex::sonar_run(true)), 15, 115);
    rflex::Framer f;
    const auto packets = f.feed(reply);
    ASSERT_FALSE(packets.empty());
    EXPECT_TRUE(rflex::parse_sonar_report(packets.back()));
  }
}

}  // namespace
}  // namespace minder::hw
