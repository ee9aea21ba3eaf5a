// Linked into the test programs that use OpenCV, and into minderd and minder-eval, which tests
// start, only when they are built with ThreadSanitizer (minder_opencv_under_tsan in
// cmake/sanitizers.cmake), for two kinds of synchronisation inside OpenCV that TSan cannot see,
// since Debian's OpenCV is not instrumented:
//  - OpenCV's pool hands work to its workers through oneTBB, so every parallel_for_ would be
//    reported as a race on the data it was given. One thread keeps every OpenCV loop on its
//    caller. Tests that set their own thread count (support/opencv_threads.hpp), and the
//    minder-eval subcommands that take one, override it; none of those runs under TSan.
//  - Each kind of matrix expression (cv::Mat::zeros, a + b, a.t(), ...) is evaluated by a
//    process-wide operation object that OpenCV creates on first use, as a function-local static
//    inside libopencv_core: its guard's check is not instrumented, so a thread that uses an
//    expression another thread used first would be reported reading the object's vtable against
//    its allocation. Creating every one of them here, before any thread starts, orders each use
//    after its creation as TSan sees it.
// Our own threads, strands, mutexes and atomics are checked as before.
#include <opencv2/core.hpp>

namespace {

const bool opencv_prepared_for_tsan = [] {
  cv::setNumThreads(1);
  // One expression of each kind of OpenCV's matrix-expression operations: initialiser, identity,
  // add and scale, per-element binary, compare, GEMM, inversion, transposition, solve.
  const cv::Mat a = cv::Mat::eye(2, 2, CV_64F);
  const cv::Mat zeros = cv::Mat::zeros(2, 2, CV_64F);
  const cv::Mat ones = cv::Mat::ones(2, 2, CV_64F);
  cv::Mat r = cv::MatExpr(a);
  r = a + ones;
  r = a.mul(ones);
  r = a / 2.0;
  r = cv::abs(a);
  r = cv::min(a, zeros);
  r = a == ones;
  r = a * a;
  r = a.inv();
  r = a.t();
  r = a.inv() * ones;
  return !r.empty();
}();

}  // namespace
