// Per-item work of one frame (one call per track) spread over OpenCV's thread pool, whose size
// is set process-wide by cv::setNumThreads (1 = everything on the calling thread), and stages
// run side by side (run_concurrently, for Pipeline::add_concurrent).
//
// parallel_for_each_index contract: fn(i) is called exactly once for every i in [0, n), in no
// particular order and possibly concurrently, so it must touch only item i's state and shared
// read-only data. Returns when every call has finished; the first exception thrown by a call is
// rethrown then. OpenCV code called from inside `fn` runs serially on that worker (OpenCV does
// not nest its pool). Called from a task of run_concurrently, the items are shared out among that
// call's threads instead: the caller works on them, and so does every thread whose task is done.
#pragma once

#include <opencv2/core/utility.hpp>

#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <vector>

namespace minder::core {
namespace detail {

class SharedLoops;
// The run_concurrently call the calling thread works for, or null.
[[nodiscard]] SharedLoops* current_shared_loops();
void run_shared_loop(SharedLoops& loops, std::size_t n, const std::function<void(std::size_t)>& fn);

}  // namespace detail

template <class F>
void parallel_for_each_index(std::size_t n, F&& fn) {
  if (n == 0) return;
  if (detail::SharedLoops* loops = detail::current_shared_loops(); loops && n > 1) {
    detail::run_shared_loop(*loops, n, std::function<void(std::size_t)>(std::ref(fn)));
    return;
  }
  if (n == 1 || cv::getNumThreads() <= 1) {
    for (std::size_t i = 0; i < n; ++i) fn(i);
    return;
  }
  std::exception_ptr failure;
  std::mutex mutex;
  cv::parallel_for_(
      cv::Range(0, static_cast<int>(n)),
      [&](const cv::Range& r) {
        for (int i = r.start; i < r.end; ++i) {
          try {
            fn(static_cast<std::size_t>(i));
          } catch (...) {
            const std::lock_guard lock(mutex);
            if (!failure) failure = std::current_exception();
          }
        }
      },
      static_cast<double>(n));
  if (failure) std::rethrow_exception(failure);
}

// Runs every task once, concurrently on OpenCV's pool (serially with one thread, or when called
// from inside another run_concurrently). While the tasks run, the parallel_for_each_index loops
// they start are shared among the threads (see above), so a thread whose task ends early helps
// with the others' per-item work instead of idling. Returns when every task and every loop has
// finished; the first exception a task threw is rethrown then.
void run_concurrently(const std::vector<std::function<void()>>& tasks);

}  // namespace minder::core
