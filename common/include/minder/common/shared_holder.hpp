// A shared_ptr that threads load and replace concurrently: what std::atomic<std::shared_ptr>
// offers (load, store, exchange), guarded by a mutex. ThreadSanitizer sees this lock, whereas
// libstdc++'s std::atomic<std::shared_ptr> locks with a bit of its control-block pointer that
// TSan does not model, so a race inlined into it would go unreported.
//
// Thread-safety: every member may be called from any thread concurrently. load() returns a copy
// that stays valid however the holder changes afterwards. store() and exchange() swap under the
// lock and release the replaced pointer after it, so a pointee whose last owner was the holder is
// destroyed outside the lock: its destructor may block, take other locks or load this holder.
// The lock is held only to copy or swap a pointer.
#pragma once

#include <memory>
#include <mutex>
#include <utility>

namespace minder::common {

template <class T>
class SharedHolder {
 public:
  SharedHolder() = default;
  explicit SharedHolder(std::shared_ptr<T> initial) : ptr_(std::move(initial)) {}
  SharedHolder(const SharedHolder&) = delete;
  SharedHolder& operator=(const SharedHolder&) = delete;

  [[nodiscard]] std::shared_ptr<T> load() const {
    std::lock_guard lock(mutex_);
    return ptr_;
  }

  // Replaces the pointer; the one replaced is released after the lock.
  void store(std::shared_ptr<T> desired) { static_cast<void>(exchange(std::move(desired))); }

  // Replaces the pointer and returns the one replaced (its release is the caller's).
  [[nodiscard]] std::shared_ptr<T> exchange(std::shared_ptr<T> desired) {
    {
      std::lock_guard lock(mutex_);
      ptr_.swap(desired);
    }
    return desired;
  }

 private:
  mutable std::mutex mutex_;
  std::shared_ptr<T> ptr_;
};

}  // namespace minder::common
