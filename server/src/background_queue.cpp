#include <minder/server/background_queue.hpp>

#include <minder/core/thread_priority.hpp>
#include <minder/server/log.hpp>

#include <boost/asio/post.hpp>

namespace minder::server {

BackgroundQueue::BackgroundQueue(std::size_t capacity, int nice) : capacity_(capacity) {
  // The first job on the pool's one thread lowers that thread for every later job.
  boost::asio::post(thread_, [nice] {
    if (const auto e = core::lower_this_thread_priority(nice))
      MINDER_LOG(warn, "gallery") << "background work keeps its priority (nice " << nice << "): " << e.message();
  });
}

BackgroundQueue::~BackgroundQueue() { join(); }

bool BackgroundQueue::try_post(std::function<void()> job) {
  for (std::size_t n = pending_.load(); ;) {
    if (n >= capacity_) return false;
    if (pending_.compare_exchange_weak(n, n + 1)) break;
  }
  boost::asio::post(thread_, [this, job = std::move(job)] {
    struct Done {
      std::atomic<std::size_t>& pending;
      ~Done() { pending.fetch_sub(1); }
    } done{pending_};
    job();
  });
  return true;
}

void BackgroundQueue::join() { thread_.join(); }

}  // namespace minder::server
