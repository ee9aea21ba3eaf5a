// ReplayBytePort — a BytePort with the recording behind it instead of a device: reads return the
// recorded device→host bytes in order (paced to their recorded times, or as fast as the driver
// reads), writes are accepted at once and compared with the recorded host→device bytes. When the
// recording is exhausted, reads stay pending (a quiet device) until close().
//
// One ReplayLine per link is shared by every port its opener makes, so a reconnect continues where
// the last port stopped. Thread-safety: a port is used from its executor (the driver's strand);
// the line's counters may be read from any thread.
#pragma once

#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>

#include <minder/hardware/byte_port.hpp>
#include <minder/hardware/record/link_log.hpp>

namespace minder::hw {

enum class ReplayPacing { as_fast_as_possible, recorded };

class ReplayLine {
 public:
  // `origin` is the wall-clock instant recorded time 0 maps to (shared by every link of a replay).
  ReplayLine(LinkLog log, ReplayPacing pacing, std::chrono::steady_clock::time_point origin);

  struct Next {
    const std::uint8_t* data = nullptr;
    std::size_t size = 0;
    std::chrono::steady_clock::time_point due;
  };
  // The unread rest of the current device→host chunk; size 0 = the recording is exhausted.
  [[nodiscard]] Next peek();
  void consume(std::size_t n);
  // Compares written bytes with the recorded host→device stream.
  void wrote(const std::uint8_t* data, std::size_t n);

  [[nodiscard]] std::uint64_t delivered() const { return delivered_.load(); }
  [[nodiscard]] std::uint64_t written() const { return written_.load(); }
  [[nodiscard]] std::uint64_t write_mismatches() const { return mismatches_.load(); }
  [[nodiscard]] ReplayPacing pacing() const { return pacing_; }

 private:
  std::mutex mu_;
  std::vector<std::uint8_t> rx_, tx_;          // concatenated streams
  std::vector<std::pair<std::size_t, std::int64_t>> rx_chunks_;  // (end offset in rx_, t_ns)
  std::size_t rx_at_ = 0, chunk_ = 0, tx_at_ = 0;
  ReplayPacing pacing_;
  std::chrono::steady_clock::time_point origin_;
  std::atomic<std::uint64_t> delivered_{0}, written_{0}, mismatches_{0};
};

// A PortOpener whose ports play `line`.
[[nodiscard]] PortOpener replay_opener(std::shared_ptr<ReplayLine> line);

}  // namespace minder::hw
