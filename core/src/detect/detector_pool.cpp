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

bool DetectorPool::spread(const cv::Mat& image, std::size_t slices) {
  const auto threads = static_cast<std::size_t>(std::max(1, cv::getNumThreads()));
  const std::size_t want = std::min(threads, slices);
  if (!factory_ || want < 2 || !region_detector(primary())) return false;
  detail::require_image(image);  // the same error as one instance gives, before any work starts
  while (instances_.size() < want) add_instance();
  return true;
}

template <class Result, class One>
std::vector<Result> DetectorPool::per_slice(std::size_t slices, One one) {
  std::vector<detail::RegionDetector*> idle;
  for (const auto& d : instances_) idle.push_back(region_detector(*d));

  // Which instance scans which slice does not matter (a detector keeps no state between calls),
  // so the slices are taken first come, first served: a large window does not hold up the rest.
  std::mutex mutex;
  std::vector<Result> found(slices);
  parallel_for_each_index(slices, [&](std::size_t i) {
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
    found[i] = one(*detector, i);
  });
  return found;
}

std::vector<Detection> DetectorPool::detect(const cv::Mat& image, const std::vector<ScanSlice>& slices) {
  if (!spread(image, slices.size())) return primary().detect(image, slices);
  return detail::merge_slices(per_slice<std::vector<Detection>>(
      slices.size(), [&](detail::RegionDetector& d, std::size_t i) { return d.detect_slice(image, slices[i]); }));
}

ScanResult DetectorPool::scan(const cv::Mat& image, const std::vector<ScanSlice>& slices) {
  if (!spread(image, slices.size())) return primary().scan(image, slices);
  return detail::merge_scans(per_slice<ScanResult>(
      slices.size(), [&](detail::RegionDetector& d, std::size_t i) { return d.scan_slice(image, slices[i]); }));
}

}  // namespace minder::core
