// Linked into the test programs that use OpenCV only when they are built with ThreadSanitizer
// (tests/CMakeLists.txt): OpenCV's pool hands work to its workers through oneTBB, whose
// synchronisation TSan cannot see, so every parallel_for_ would be reported as a race on the
// data it was given. One thread keeps every OpenCV loop on its caller. Tests that set their own
// thread count (support/opencv_threads.hpp) override it for their scope; none of those is a
// concurrency test.
#include <opencv2/core/utility.hpp>

namespace {

const bool opencv_on_one_thread = [] {
  cv::setNumThreads(1);
  return true;
}();

}  // namespace
