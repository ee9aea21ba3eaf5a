// Work that must not take CPU from the frame path: one thread of its own at a lowered priority
// (a nice value, core::lower_this_thread_priority), with a bounded number of jobs waiting. The
// gallery's work runs here (decoding, detecting and aligning uploaded photos, SQLite writes with
// their fsync), so it never holds one of the perception pool's threads and the scheduler gives
// it what the frame path leaves.
//
// Jobs run one at a time in the order posted: the queue is also the strand that serialises the
// gallery's writers. try_post() refuses a job when `capacity` are already waiting or running, so a
// burst of uploads is answered at once (503, try again) instead of piling up without bound.
//
// Thread-safety: try_post() may be called from any thread, also from a job. join() waits for the
// jobs posted so far and stops the thread; jobs posted after it do not run.
#pragma once

#include <boost/asio/thread_pool.hpp>

#include <atomic>
#include <cstddef>
#include <functional>

namespace minder::server {

class BackgroundQueue {
 public:
  BackgroundQueue(std::size_t capacity, int nice);
  ~BackgroundQueue();
  BackgroundQueue(const BackgroundQueue&) = delete;
  BackgroundQueue& operator=(const BackgroundQueue&) = delete;

  // Queues `job`; false (and `job` dropped) when `capacity` jobs are waiting or running. A job's
  // exception is the job's own: let none escape (it would end the process).
  [[nodiscard]] bool try_post(std::function<void()> job);
  // Jobs waiting or running.
  [[nodiscard]] std::size_t pending() const { return pending_.load(); }
  [[nodiscard]] std::size_t capacity() const { return capacity_; }
  void join();

 private:
  std::size_t capacity_;
  std::atomic<std::size_t> pending_{0};
  boost::asio::thread_pool thread_{1};
};

}  // namespace minder::server
