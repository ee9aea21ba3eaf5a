// Latest-frame-wins feeding of the perception core (MediaPipe's flow limiter, in its simplest
// form): one frame in flight on the perception strand, at most one waiting; a newer frame
// replaces the waiting one and the replaced frame is counted as dropped. The capture thread
// never blocks on the core, and the core always works on the newest frame.
//
// Thread-safety: submit() and counters() may be called from any thread. `process` runs on the
// strand only, one frame at a time, so it may own non-thread-safe stages.
#pragma once

#include <minder/core/types.hpp>

#include <boost/asio/any_io_executor.hpp>
#include <boost/asio/strand.hpp>

#include <atomic>
#include <chrono>
#include <functional>
#include <mutex>
#include <optional>

namespace minder::server {

struct CapturedFrame {
  core::Frame frame;
  std::chrono::steady_clock::time_point captured;  // when the capture thread got it
};

class PerceptionLoop {
 public:
  using Process = std::function<void(CapturedFrame&)>;

  struct Counters {
    std::uint64_t submitted = 0;
    std::uint64_t processed = 0;
    std::uint64_t dropped = 0;
  };

  PerceptionLoop(boost::asio::any_io_executor pool, Process process);

  void submit(CapturedFrame f);
  [[nodiscard]] Counters counters() const;
  // The strand the core runs on: post work here to touch the stages between frames.
  [[nodiscard]] const boost::asio::strand<boost::asio::any_io_executor>& strand() const { return strand_; }

 private:
  void drain();

  boost::asio::strand<boost::asio::any_io_executor> strand_;
  Process process_;
  mutable std::mutex mutex_;
  std::optional<CapturedFrame> slot_;
  std::atomic<bool> scheduled_{false};
  std::atomic<std::uint64_t> submitted_{0};
  std::atomic<std::uint64_t> processed_{0};
  std::atomic<std::uint64_t> dropped_{0};
};

}  // namespace minder::server
