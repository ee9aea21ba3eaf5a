// The recording seam: link logs on disk, the recording decorator over a real pty, and the replay
// port that answers from a log.
#include <gtest/gtest.h>

#include <unistd.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <string>

#include <boost/asio/io_context.hpp>
#include <boost/asio/read.hpp>
#include <boost/asio/write.hpp>

#include <minder/hardware/record/link_log.hpp>
#include <minder/hardware/record/recording_byte_port.hpp>
#include <minder/hardware/record/replay_byte_port.hpp>
#include <minder/hardware/serial_byte_port.hpp>

#include "support/pty_pair.hpp"

namespace {

namespace fs = std::filesystem;
namespace net = boost::asio;
using namespace minder::hw;

fs::path temp_file(const std::string& name) {
  return fs::temp_directory_path() / ("minder-link-" + name + "-" + std::to_string(::getpid()) + ".mlink");
}

std::vector<std::uint8_t> bytes(const std::string& s) { return {s.begin(), s.end()}; }

std::vector<std::uint8_t> stream(const LinkLog& log, Direction d) {
  std::vector<std::uint8_t> out;
  for (const auto& c : log.chunks)
    if (c.direction == d) out.insert(out.end(), c.bytes.begin(), c.bytes.end());
  return out;
}

RecordClock counting_clock() {
  return [n = std::int64_t{0}]() mutable { return n += 1000; };
}

TEST(LinkLog, RoundTripsChunksInOrderWithTimes) {
  const auto file = temp_file("roundtrip");
  {
    LinkLogWriter w(file, "ptz", counting_clock());
    w.append(Direction::to_device, "\x81\x09", 2);
    w.append(Direction::from_device, "\x90\x50\xFF", 3);
    EXPECT_EQ(w.bytes(Direction::to_device), 2u);
    EXPECT_EQ(w.bytes(Direction::from_device), 3u);
  }
  const auto log = read_link_log(file);
  EXPECT_EQ(log.device, "ptz");
  ASSERT_EQ(log.chunks.size(), 2u);
  EXPECT_EQ(log.chunks[0].direction, Direction::to_device);
  EXPECT_EQ(log.chunks[0].bytes, (std::vector<std::uint8_t>{0x81, 0x09}));
  EXPECT_EQ(log.chunks[1].direction, Direction::from_device);
  EXPECT_EQ(log.chunks[1].t_ns, 2000);
  EXPECT_EQ(log.chunks[1].bytes, (std::vector<std::uint8_t>{0x90, 0x50, 0xFF}));
  fs::remove(file);
}

TEST(LinkLog, TruncatedRecordNamesTheFileAndTheRecordOffset) {
  const auto file = temp_file("cut");
  {
    LinkLogWriter w(file, "laser", counting_clock());
    w.append(Direction::to_device, "GD0044", 6);
    w.append(Direction::from_device, "GD0044\n00P\n", 11);
  }
  const std::uint64_t header = 8 + 2 + 2 + 5, first = 1 + 8 + 4 + 6;
  fs::resize_file(file, fs::file_size(file) - 3);
  try {
    (void)read_link_log(file);
    FAIL() << "a cut log must not read";
  } catch (const RecordingError& e) {
    EXPECT_EQ(e.file(), file);
    EXPECT_EQ(e.offset(), header + first);
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
  }
  fs::remove(file);
}

TEST(LinkLog, RejectsAFileThatIsNotALinkLog) {
  const auto file = temp_file("junk");
  std::ofstream(file) << "{\"not\": \"a link log\"}";
  EXPECT_THROW((void)read_link_log(file), RecordingError);
  fs::remove(file);
  EXPECT_THROW((void)read_link_log(file), RecordingError);  // missing
}

TEST(RecordingBytePort, LogsWhatCrossedAPtyInBothDirections) {
  net::io_context ioc;
  minder::test::PtyPair pty(ioc.get_executor());
  const auto file = temp_file("pty");
  auto log = std::make_shared<LinkLogWriter>(file, "motors", counting_clock());
  error_code ec;
  auto port = recording_opener(serial_port_opener(pty.slave_path(), 9600), log)(ioc.get_executor(), ec);
  ASSERT_TRUE(port) << ec.message();

  const std::array<unsigned char, 3> cmd{0x80, 0x01, 0x04};
  std::array<unsigned char, 3> at_device{};
  net::async_write(*port, net::buffer(cmd), [](error_code e, std::size_t) { EXPECT_FALSE(e); });
  net::async_read(pty.master(), net::buffer(at_device), [](error_code e, std::size_t) { EXPECT_FALSE(e); });
  ioc.run();
  ioc.restart();
  const std::string reply = "ok!";
  std::array<char, 3> at_host{};
  net::async_write(pty.master(), net::buffer(reply), [](error_code e, std::size_t) { EXPECT_FALSE(e); });
  net::async_read(*port, net::buffer(at_host), [](error_code e, std::size_t) { EXPECT_FALSE(e); });
  ioc.run();
  port->close();
  EXPECT_EQ(at_device, cmd);

  const auto read = read_link_log(file);
  EXPECT_EQ(stream(read, Direction::to_device), (std::vector<std::uint8_t>{0x80, 0x01, 0x04}));
  EXPECT_EQ(stream(read, Direction::from_device), bytes("ok!"));
  fs::remove(file);
}

LinkLog sample_log() {
  LinkLog log{"laser", {}};
  log.chunks.push_back({Direction::to_device, 0, bytes("Q1")});
  log.chunks.push_back({Direction::from_device, 10, bytes("R1")});
  log.chunks.push_back({Direction::to_device, 20, bytes("Q2")});
  log.chunks.push_back({Direction::from_device, 30, bytes("R22")});
  return log;
}

TEST(ReplayBytePort, AnswersWithTheRecordedDeviceBytesAndChecksWhatIsWritten) {
  net::io_context ioc;
  auto line = std::make_shared<ReplayLine>(sample_log(), ReplayPacing::as_fast_as_possible, std::chrono::steady_clock::now());
  error_code ec;
  auto port = replay_opener(line)(ioc.get_executor(), ec);
  ASSERT_TRUE(port);
  std::array<char, 5> got{};
  net::async_write(*port, net::buffer(std::string_view("Q1Q2")), [](error_code e, std::size_t n) {
    EXPECT_FALSE(e);
    EXPECT_EQ(n, 4u);
  });
  net::async_read(*port, net::buffer(got), [](error_code e, std::size_t n) {
    EXPECT_FALSE(e);
    EXPECT_EQ(n, 5u);
  });
  ioc.run();
  EXPECT_EQ(std::string(got.data(), got.size()), "R1R22");
  EXPECT_EQ(line->delivered(), 5u);
  EXPECT_EQ(line->write_mismatches(), 0u);

  // Past the recording: writes that differ are counted, and a read waits like a quiet device
  // until the port is closed.
  ioc.restart();
  net::async_write(*port, net::buffer(std::string_view("XY")), [](error_code, std::size_t) {});
  std::array<char, 1> more{};
  error_code read_ec;
  net::async_read(*port, net::buffer(more), [&](error_code e, std::size_t) { read_ec = e; });
  ioc.run_for(std::chrono::milliseconds(50));
  EXPECT_FALSE(read_ec);
  port->close();
  ioc.restart();
  ioc.run();
  EXPECT_EQ(read_ec, net::error::operation_aborted);
  EXPECT_EQ(line->write_mismatches(), 2u);
}

TEST(ReplayBytePort, AReconnectContinuesWhereThePreviousPortStopped) {
  net::io_context ioc;
  auto line = std::make_shared<ReplayLine>(sample_log(), ReplayPacing::as_fast_as_possible, std::chrono::steady_clock::now());
  error_code ec;
  const auto opener = replay_opener(line);
  std::array<char, 2> first{}, second{};
  {
    auto port = opener(ioc.get_executor(), ec);
    net::async_read(*port, net::buffer(first), [](error_code e, std::size_t) { EXPECT_FALSE(e); });
    ioc.run();
  }
  ioc.restart();
  auto port = opener(ioc.get_executor(), ec);
  net::async_read(*port, net::buffer(second), [](error_code e, std::size_t) { EXPECT_FALSE(e); });
  ioc.run();
  EXPECT_EQ(std::string(first.data(), 2), "R1");
  EXPECT_EQ(std::string(second.data(), 2), "R2");
}

}  // namespace
