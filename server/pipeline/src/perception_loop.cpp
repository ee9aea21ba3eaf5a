#include <minder/server/perception_loop.hpp>

#include <boost/asio/post.hpp>

namespace minder::server {

PerceptionLoop::PerceptionLoop(boost::asio::any_io_executor pool, Process process)
    : strand_(boost::asio::make_strand(std::move(pool))), process_(std::move(process)) {}

void PerceptionLoop::submit(CapturedFrame f) {
  submitted_.fetch_add(1, std::memory_order_relaxed);
  {
    std::lock_guard lock(mutex_);
    if (slot_) dropped_.fetch_add(1, std::memory_order_relaxed);
    slot_ = std::move(f);
  }
  // Only one drain is ever queued on the strand; it picks up whatever is newest when it runs.
  if (!scheduled_.exchange(true)) boost::asio::post(strand_, [this] { drain(); });
}

void PerceptionLoop::drain() {
  std::optional<CapturedFrame> f;
  {
    std::lock_guard lock(mutex_);
    f.swap(slot_);
  }
  if (f) {
    process_(*f);
    processed_.fetch_add(1, std::memory_order_relaxed);
  }
  // One frame per strand turn, so work posted between frames (reconfiguration) is not starved.
  // The flag is cleared under the lock: a submit() after this point sees it clear and posts.
  std::lock_guard lock(mutex_);
  if (slot_) boost::asio::post(strand_, [this] { drain(); });
  else scheduled_.store(false);
}

PerceptionLoop::Counters PerceptionLoop::counters() const {
  return {submitted_.load(), processed_.load(), dropped_.load()};
}

}  // namespace minder::server
