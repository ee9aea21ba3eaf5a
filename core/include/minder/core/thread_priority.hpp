// The scheduling priority of the calling thread, for work that must yield the CPU to the frame
// path (enrolment, retraining). On Linux a nice value belongs to one thread, so this lowers only
// the caller; lowering needs no privilege.
#pragma once

#include <system_error>

namespace minder::core {

// Raises the calling thread's nice value to `nice` (0 to 19; larger = yields more). A thread
// already at or above it is left alone: this never raises a priority. Returns the OS error when
// the value cannot be set (the thread keeps running at its old priority).
std::error_code lower_this_thread_priority(int nice);

// The calling thread's nice value.
[[nodiscard]] int this_thread_nice();

}  // namespace minder::core
