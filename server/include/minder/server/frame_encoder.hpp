// JPEG frames for the stream's `frames` topic: a frame is encoded only when a client watches, at
// the highest rate any client asks for (Broadcaster::frame_demand_fps), downscaled to
// stream.max_frame_width, on its own strand so the perception strand never waits for it. While
// one frame is being encoded newer ones are skipped rather than queued (counted).
//
// Thread-safety: offer() from one thread at a time (the perception strand); set_quality() and
// the counters from any thread.
#pragma once

#include <minder/api/broadcaster.hpp>
#include <minder/core/types.hpp>

#include <boost/asio/strand.hpp>
#include <boost/asio/thread_pool.hpp>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>

namespace minder::server {

class FrameEncoder {
 public:
  using Executor = boost::asio::strand<boost::asio::thread_pool::executor_type>;

  FrameEncoder(Executor strand, std::shared_ptr<api::Broadcaster> broadcaster);

  void set_quality(int jpeg_quality, int max_width);
  // The frame `r` came from, captured at `captured` (for the stream's latency figures).
  void offer(const core::Frame& frame, const core::FrameResult& r, std::chrono::steady_clock::time_point captured);

  [[nodiscard]] std::uint64_t encoded() const { return encoded_.load(); }
  [[nodiscard]] std::uint64_t skipped() const { return skipped_.load(); }

 private:
  Executor strand_;
  std::shared_ptr<api::Broadcaster> broadcaster_;
  std::atomic<bool> busy_{false};
  double last_t_ = -1e300;  // offer() only
  std::atomic<int> quality_{75};
  std::atomic<int> max_width_{960};
  std::atomic<std::uint64_t> encoded_{0};
  std::atomic<std::uint64_t> skipped_{0};
};

}  // namespace minder::server
