// OpenCV's thread count (cv::setNumThreads, process-wide) for one scope, restored after it.
// Not thread-safe: set it from the test's thread, around the code under test.
#pragma once

#include <opencv2/core/utility.hpp>

namespace minder::test {

class OpenCvThreads {
 public:
  explicit OpenCvThreads(int n) : before_(cv::getNumThreads()) { cv::setNumThreads(n); }
  ~OpenCvThreads() { cv::setNumThreads(before_); }
  OpenCvThreads(const OpenCvThreads&) = delete;
  OpenCvThreads& operator=(const OpenCvThreads&) = delete;

 private:
  int before_;
};

}  // namespace minder::test
