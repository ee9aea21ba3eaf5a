// The thread of a simulator host: an io_context run on its own thread, started once the host's
// state is ready and stopped by the host's destructor after a last step on the loop; run_sync()
// runs a step on the loop from another thread and waits for it. Thread-safety: start() and stop()
// from the owning thread; run_sync() from any thread but the loop's.
#pragma once

#include <future>
#include <thread>
#include <utility>

#include <boost/asio/io_context.hpp>
#include <boost/asio/post.hpp>

namespace minder::hw::sim::detail {

class HostLoop {
 public:
  boost::asio::io_context io;

  template <class F>
  void start(F first) {
    thread_ = std::thread([this, first = std::move(first)]() mutable {
      first();
      io.run();
    });
  }

  template <class F>
  void stop(F last) {
    boost::asio::post(io, [this, last = std::move(last)]() mutable {
      last();
      io.stop();
    });
    thread_.join();
  }

  template <class F>
  void run_sync(F&& f) {
    std::promise<void> done;
    boost::asio::post(io, [&] {
      f();
      done.set_value();
    });
    done.get_future().wait();
  }

 private:
  std::thread thread_;
};

}  // namespace minder::hw::sim::detail
