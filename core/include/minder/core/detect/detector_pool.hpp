// Several instances of one face detector, so that the slices of one detection (the search
// windows of a region frame) run in parallel on OpenCV's pool (parallel_for_each_index, sized by
// cv::setNumThreads). Each slice runs on an instance no other slice holds at that moment, and
// the per-slice results are merged in the slices' order exactly as one instance's
// detect(image, slices) merges them, so the result is the same for any number of threads.
//
// Instances come from the factory, built the first time more slices can run at once than
// instances exist (at most one per thread), and are kept. Without a factory, with one thread or
// one slice, or for a detector that is not one of the built-in methods (whose merge rule the
// pool does not know), detect() is the primary instance's detect(image, slices).
// Not thread-safe itself: one caller at a time (the perception strand).
#pragma once

#include <minder/core/face_detector.hpp>

#include <functional>
#include <memory>
#include <vector>

namespace minder::core {
namespace detail {
class RegionDetector;
}

class DetectorPool {
 public:
  using Factory = std::function<std::unique_ptr<FaceDetector>()>;

  // `primary` must not be null (std::invalid_argument); `factory` builds more of the same.
  explicit DetectorPool(std::unique_ptr<FaceDetector> primary, Factory factory = {});

  [[nodiscard]] FaceDetector& primary() { return *instances_.front(); }
  [[nodiscard]] const FaceDetector& primary() const { return *instances_.front(); }
  // primary().detect(image, slices), its slices spread over the instances.
  [[nodiscard]] std::vector<Detection> detect(const cv::Mat& image, const std::vector<ScanSlice>& slices);
  // primary().scan(image, slices) (faces and candidates), spread the same way.
  [[nodiscard]] ScanResult scan(const cv::Mat& image, const std::vector<ScanSlice>& slices);
  // Instances built so far (the primary included).
  [[nodiscard]] std::size_t size() const { return instances_.size(); }

 private:
  detail::RegionDetector& add_instance();  // from the factory; throws std::logic_error for another kind
  // Whether the slices are spread at all; if so, instances for them exist afterwards.
  bool spread(const cv::Mat& image, std::size_t slices);
  // `one(detector, i)` for every slice i, each on an instance no other slice holds meanwhile.
  template <class Result, class One>
  std::vector<Result> per_slice(std::size_t slices, One one);

  std::vector<std::unique_ptr<FaceDetector>> instances_;
  Factory factory_;
};

}  // namespace minder::core
