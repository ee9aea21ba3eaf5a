// Per-item work of one frame (one call per track) spread over OpenCV's thread pool, whose size
// is set process-wide by cv::setNumThreads (1 = everything on the calling thread). OpenCV code
// called from inside `fn` runs serially on that worker (OpenCV does not nest its pool).
//
// Contract: fn(i) is called exactly once for every i in [0, n), in no particular order and
// possibly concurrently, so it must touch only item i's state and shared read-only data. Returns
// when every call has finished; the first exception thrown by a call is rethrown then.
#pragma once

#include <opencv2/core/utility.hpp>

#include <cstddef>
#include <exception>
#include <mutex>

namespace minder::core {

template <class F>
void parallel_for_each_index(std::size_t n, F&& fn) {
  if (n == 0) return;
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

}  // namespace minder::core
