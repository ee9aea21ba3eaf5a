// The capture thread: pulls frames from a FrameSource and hands them to a callback (the
// PerceptionLoop), paced to the source's rate unless the source is live (a camera paces
// itself) or unpaced (fps 0). Blocking reads never touch an I/O thread.
//
// Thread-safety: start()/stop() from one controlling thread; state() from any thread.
#pragma once

#include <minder/core/source/frame_source.hpp>
#include <minder/server/perception_loop.hpp>

#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

namespace minder::server {

class FrameCapture {
 public:
  enum class State { running, ended, stopped, failed };
  using Sink = std::function<void(CapturedFrame)>;

  FrameCapture(std::unique_ptr<core::FrameSource> source, Sink sink);
  ~FrameCapture();  // stops and joins
  FrameCapture(const FrameCapture&) = delete;
  FrameCapture& operator=(const FrameCapture&) = delete;

  void start();
  void stop();
  [[nodiscard]] State state() const { return state_.load(); }
  [[nodiscard]] std::string description() const { return description_; }
  [[nodiscard]] std::uint64_t captured() const { return captured_.load(); }
  [[nodiscard]] std::string error() const;

 private:
  void run();

  std::unique_ptr<core::FrameSource> source_;
  Sink sink_;
  std::string description_;
  std::thread thread_;
  std::atomic<bool> stop_requested_{false};
  std::atomic<State> state_{State::stopped};
  std::atomic<std::uint64_t> captured_{0};
  mutable std::mutex error_mutex_;
  std::string error_;
};

[[nodiscard]] const char* to_string(FrameCapture::State s);

}  // namespace minder::server
