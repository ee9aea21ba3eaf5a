#include <minder/core/thread_priority.hpp>

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>

namespace minder::core {

namespace {

// PRIO_PROCESS with a thread id addresses that one thread on Linux (setpriority(2), BUGS).
id_t this_thread_id() { return static_cast<id_t>(gettid()); }

}  // namespace

int this_thread_nice() {
  errno = 0;
  return getpriority(PRIO_PROCESS, this_thread_id());  // -1 is a valid value: callers check errno if they must
}

std::error_code lower_this_thread_priority(int nice) {
  const int target = std::clamp(nice, 0, 19);
  if (this_thread_nice() >= target) return {};
  if (setpriority(PRIO_PROCESS, this_thread_id(), target) != 0) return {errno, std::system_category()};
  return {};
}

}  // namespace minder::core
