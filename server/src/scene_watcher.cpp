#include <minder/server/scene_watcher.hpp>

#include <algorithm>

namespace minder::server {

SceneWatcher::SceneWatcher(std::unique_ptr<core::FrameSource> source, const core::attention::ObjectDetectorParams& params,
                           int detect_every, std::shared_ptr<core::attention::ObjectRegistry> registry)
    : params_(params),
      every_(static_cast<std::uint64_t>(std::max(detect_every, 1))),
      registry_(std::move(registry)),
      capture_(std::move(source), [this](CapturedFrame f) { on_frame(f); }) {}

void SceneWatcher::on_frame(const CapturedFrame& f) {
  // The first frame is detected at once, so objects are there as soon as the camera is.
  if (seen_++ % every_ != 0 || f.frame.image.empty()) return;
  registry_->set_detected(core::attention::detect_objects(f.frame.image, params_), f.frame.image.size());
  detections_.fetch_add(1, std::memory_order_relaxed);
}

nlohmann::json SceneWatcher::status() const {
  const std::string err = capture_.error();
  return {{"description", capture_.description()},
          {"state", to_string(capture_.state())},
          {"error", err.empty() ? nlohmann::json(nullptr) : nlohmann::json(err)},
          {"frames", frames()},
          {"detections", detections()}};
}

}  // namespace minder::server
