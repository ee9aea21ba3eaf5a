#include <minder/core/parallel.hpp>

#include <algorithm>
#include <condition_variable>

namespace minder::core {
namespace detail {

// One parallel_for_each_index loop started inside a task. Guarded by SharedLoops::mutex_.
struct SharedLoop {
  const std::function<void(std::size_t)>* fn = nullptr;
  std::size_t n = 0;
  std::size_t next = 0;      // the next item nobody has claimed
  std::size_t finished = 0;  // items done
  std::exception_ptr failure;
};

// The state of one run_concurrently call. A thread only ever waits for items that other threads
// have claimed and are running, and a running item never waits for a waiting thread, so the
// waits cannot form a cycle.
class SharedLoops {
 public:
  explicit SharedLoops(const std::vector<std::function<void()>>& tasks) : tasks_(tasks) {}

  // The body of each of the call's threads: take tasks while there are any, then help with the
  // loops until every task has finished.
  void work() {
    std::unique_lock lock(mutex_);
    while (next_task_ < tasks_.size()) {
      const std::size_t t = next_task_++;
      lock.unlock();
      std::exception_ptr failure;
      try {
        tasks_[t]();
      } catch (...) {
        failure = std::current_exception();
      }
      lock.lock();
      if (failure && !failure_) failure_ = failure;
      ++tasks_done_;
      changed_.notify_all();
    }
    while (true) {
      if (!open_.empty()) {
        run_item(*open_.front(), lock);
      } else if (tasks_done_ == tasks_.size()) {
        break;
      } else {
        changed_.wait(lock);
      }
    }
  }

  void run_loop(std::size_t n, const std::function<void(std::size_t)>& fn) {
    SharedLoop loop;
    loop.fn = &fn;
    loop.n = n;
    std::unique_lock lock(mutex_);
    open_.push_back(&loop);
    changed_.notify_all();
    while (loop.next < loop.n) run_item(loop, lock);
    changed_.wait(lock, [&] { return loop.finished == loop.n; });
    lock.unlock();
    if (loop.failure) std::rethrow_exception(loop.failure);
  }

  [[nodiscard]] std::exception_ptr failure() const { return failure_; }

 private:
  // Claims `loop`'s next item and runs it without the lock. Called with the lock held and an
  // unclaimed item left.
  void run_item(SharedLoop& loop, std::unique_lock<std::mutex>& lock) {
    const std::size_t i = loop.next++;
    if (loop.next == loop.n) std::erase(open_, &loop);
    lock.unlock();
    std::exception_ptr failure;
    try {
      (*loop.fn)(i);
    } catch (...) {
      failure = std::current_exception();
    }
    lock.lock();
    if (failure && !loop.failure) loop.failure = failure;
    if (++loop.finished == loop.n) changed_.notify_all();
  }

  const std::vector<std::function<void()>>& tasks_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::size_t next_task_ = 0;
  std::size_t tasks_done_ = 0;
  std::vector<SharedLoop*> open_;  // loops with unclaimed items
  std::exception_ptr failure_;
};

namespace {
thread_local SharedLoops* t_current = nullptr;
}  // namespace

SharedLoops* current_shared_loops() { return t_current; }

void run_shared_loop(SharedLoops& loops, std::size_t n, const std::function<void(std::size_t)>& fn) {
  loops.run_loop(n, fn);
}

}  // namespace detail

void run_concurrently(const std::vector<std::function<void()>>& tasks) {
  const auto threads = static_cast<std::size_t>(std::max(1, cv::getNumThreads()));
  if (tasks.size() < 2 || threads < 2 || detail::current_shared_loops()) {
    for (const auto& task : tasks) task();
    return;
  }
  detail::SharedLoops loops(tasks);
  const int workers = static_cast<int>(std::min(threads, tasks.size()));
  // Each stripe is one worker taking tasks from the shared list, so it does not matter whether
  // OpenCV runs the stripes at once or one after the other on the same thread.
  cv::parallel_for_(
      cv::Range(0, workers),
      [&](const cv::Range& r) {
        for (int w = r.start; w < r.end; ++w) {
          detail::SharedLoops* outer = detail::t_current;
          detail::t_current = &loops;
          loops.work();
          detail::t_current = outer;
        }
      },
      workers);
  if (loops.failure()) std::rethrow_exception(loops.failure());
}

}  // namespace minder::core
