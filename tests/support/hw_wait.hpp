// Helpers for hardware tests: an io_context on a background thread, and polling for a condition
// with a generous bound (tests assert behaviour, never speed).
#pragma once

#include <chrono>
#include <thread>

#include <boost/asio/any_io_executor.hpp>
#include <boost/asio/executor_work_guard.hpp>
#include <boost/asio/io_context.hpp>

#include <minder/hardware/link_state.hpp>

namespace minder::test {

class IoThread {
 public:
  IoThread() : work_(ioc_.get_executor()), thread_([this] { ioc_.run(); }) {}
  ~IoThread() { join(); }
  void join() {
    if (!thread_.joinable()) return;
    work_.reset();
    thread_.join();
  }
  [[nodiscard]] boost::asio::any_io_executor executor() { return ioc_.get_executor(); }
  [[nodiscard]] boost::asio::io_context& context() { return ioc_; }

 private:
  boost::asio::io_context ioc_;
  boost::asio::executor_work_guard<boost::asio::io_context::executor_type> work_;
  std::thread thread_;
};

// Reconnect quickly so unplug/replug tests finish fast.
inline hw::LinkParams fast_link() {
  hw::LinkParams p;
  p.backoff_initial = std::chrono::milliseconds(10);
  p.backoff_max = std::chrono::milliseconds(100);
  return p;
}

// Polls `pred` every millisecond until it holds or `bound` passed; returns whether it held.
template <class Pred>
bool eventually(Pred pred, std::chrono::milliseconds bound = std::chrono::seconds(10)) {
  const auto end = std::chrono::steady_clock::now() + bound;
  while (std::chrono::steady_clock::now() < end) {
    if (pred()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return pred();
}

}  // namespace minder::test
