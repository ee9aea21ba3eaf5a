#include <minder/core/detect/detector_pool.hpp>

#include "region_detector.hpp"

#include <minder/core/parallel.hpp>

#include <opencv2/core/utility.hpp>

#include <algorithm>
#include <mutex>
#include <stdexcept>

namespace minder::core {

DetectorPool::DetectorPool(std::unique_ptr<FaceDetector> primary, Factory factory) : factory_(std::move(factory)) {
  if (!primary) throw std::invalid_argument("face detector: none given");
  instances_.push_back(std::move(primary));
}

namespace {

detail::RegionDetector* region_detector(FaceDetector& d) { return dynamic_cast<detail::RegionDetector*>(&d); }

}  // namespace

detail::RegionDetector& DetectorPool::add_instance() {
  auto made = factory_();
  detail::RegionDetector* r = made ? region_detector(*made) : nullptr;
  // The merge is the built-in detectors' rule: a factory must build what the primary is.
  if (!r) throw std::logic_error("detector pool: the factory built no built-in detector");
  instances_.push_back(std::move(made));
  return *r;
}

std::vector<Detection> DetectorPool::detect(const cv::Mat& image, const std::vector<ScanSlice>& slices) {
  const auto threads = static_cast<std::size_t>(std::max(1, cv::getNumThreads()));
  const std::size_t want = std::min(threads, slices.size());
  if (!factory_ || want < 2 || !region_detector(primary())) return primary().detect(image, slices);
  detail::require_image(image);  // the same error as one instance gives, before any work starts
  while (instances_.size() < want) add_instance();
  std::vector<detail::RegionDetector*> idle;
  for (const auto& d : instances_) idle.push_back(region_detector(*d));

  // Which instance scans which slice does not matter (a detector keeps no state between calls),
  // so the slices are taken first come, first served: a large window does not hold up the rest.
  std::mutex mutex;
  std::vector<std::vector<Detection>> found(slices.size());
  parallel_for_each_index(slices.size(), [&](std::size_t i) {
    detail::RegionDetector* detector = nullptr;
    {
      const std::lock_guard lock(mutex);
      // OpenCV's pool runs at most `threads` slices at once, so there is normally an idle one;
      // should it run more, another instance is built rather than two sharing one.
      detector = idle.empty() ? &add_instance() : idle.back();
      if (!idle.empty()) idle.pop_back();
    }
    struct GiveBack {
      std::mutex& mutex;
      std::vector<detail::RegionDetector*>& idle;
      detail::RegionDetector* detector;
      ~GiveBack() {
        const std::lock_guard lock(mutex);
        idle.push_back(detector);
      }
    } give_back{mutex, idle, detector};
    found[i] = detector->detect_slice(image, slices[i]);
  });
  return detail::merge_slices(std::move(found));
}

}  // namespace minder::core
