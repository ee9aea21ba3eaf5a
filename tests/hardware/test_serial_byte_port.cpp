#include <gtest/gtest.h>

#include <array>

#include <boost/asio/io_context.hpp>
#include <boost/asio/read.hpp>
#include <boost/asio/write.hpp>

#include <minder/hardware/serial_byte_port.hpp>

#include "support/pty_pair.hpp"

namespace minder::hw {
namespace {

namespace net = boost::asio;

TEST(SerialBytePort, RoundTripsThroughPtyBothWays) {
  net::io_context ioc;
  test::PtyPair pty(ioc.get_executor());
  SerialBytePort port(ioc.get_executor(), 9600);
  ASSERT_FALSE(port.open(pty.slave_path()));  // the same code path as /dev/ttyUSB0

  const std::array<std::uint8_t, 4> cmd{0x81, 0x09, 0x0A, 0xFF};  // includes LF: no translation in raw mode
  std::array<std::uint8_t, 4> seen{};
  net::async_write(port, net::buffer(cmd), [](error_code ec, std::size_t) { EXPECT_FALSE(ec); });
  net::async_read(pty.master(), net::buffer(seen), [](error_code ec, std::size_t) { EXPECT_FALSE(ec); });
  ioc.run();
  EXPECT_EQ(seen, cmd);

  ioc.restart();
  const std::array<std::uint8_t, 3> reply{0x90, 0x41, 0xFF};
  std::array<std::uint8_t, 3> got{};
  net::async_write(pty.master(), net::buffer(reply), [](error_code ec, std::size_t) { EXPECT_FALSE(ec); });
  net::async_read(port, net::buffer(got), [](error_code ec, std::size_t) { EXPECT_FALSE(ec); });
  ioc.run();
  EXPECT_EQ(got, reply);
}

TEST(SerialBytePort, OpeningAMissingDeviceIsAnErrorValue) {
  net::io_context ioc;
  SerialBytePort port(ioc.get_executor(), 115200);
  EXPECT_TRUE(port.open("/dev/minder-no-such-tty"));
  error_code ec;
  const auto opener = serial_port_opener("/dev/minder-no-such-tty", 9600);
  EXPECT_EQ(opener(ioc.get_executor(), ec), nullptr);
  EXPECT_TRUE(ec);
}

TEST(SerialBytePort, HangupOfTheMasterEndsPendingReads) {
  net::io_context ioc;
  auto pty = std::make_unique<test::PtyPair>(ioc.get_executor());
  SerialBytePort port(ioc.get_executor(), 9600);
  ASSERT_FALSE(port.open(pty->slave_path()));
  std::array<std::uint8_t, 8> buf{};
  error_code result;
  port.async_read_some(net::buffer(buf), [&](error_code ec, std::size_t) { result = ec; });
  ioc.poll();
  pty.reset();  // unplug: both pty ends closed by the "device"
  ioc.run();
  EXPECT_TRUE(result);  // EIO / EOF, which the drivers turn into "reconnecting"
}

}  // namespace
}  // namespace minder::hw
