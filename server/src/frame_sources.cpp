#include "frame_sources.hpp"

#include <minder/server/log.hpp>
#include <minder/server/replay/replay_inputs.hpp>

namespace minder::server {

FrameSources::FrameSources(std::optional<Replay> replay, FrameCapture::Sink on_frame,
                           std::shared_ptr<core::attention::ObjectRegistry> objects)
    : replay_(std::move(replay)), on_frame_(std::move(on_frame)), objects_(std::move(objects)) {}

void FrameSources::start_capture(const SourceConfig& source, const std::shared_ptr<sim::SimRig>& rig) {
  std::lock_guard lock(mutex_);
  if (stopped_) return;
  if (capture_) capture_->stop();
  capture_.reset();
  capture_error_.clear();
  try {
    std::unique_ptr<core::FrameSource> frames;
    if (replay_)
      frames = recording_frame_source(replay_->recording, replay_->pacing, replay_->on_end);
    else if (rig && simulated(source))
      frames = rig->frame_source();
    else
      frames = core::open_frame_source(frame_source_spec(source));
    capture_ = std::make_unique<FrameCapture>(std::move(frames), on_frame_);
    capture_->start();
    MINDER_LOG(info, "capture") << "source " << capture_->description();
  } catch (const std::exception& e) {
    capture_error_ = e.what();
    MINDER_LOG(error, "capture") << capture_error_;
  }
}

void FrameSources::start_scene(const AttentionConfig& attention) {
  std::lock_guard lock(mutex_);
  if (scene_) scene_->stop();
  scene_.reset();
  if (attention.scene_source.empty()) return;
  try {
    scene_ = std::make_unique<SceneWatcher>(core::open_frame_source(core::parse_source_spec(attention.scene_source)),
                                            attention.stage.objects, attention.stage.detect_every, objects_);
    scene_->start();
    MINDER_LOG(info, "attention") << "scene source " << attention.scene_source;
  } catch (const std::exception& e) {
    MINDER_LOG(error, "attention") << "scene source " << attention.scene_source << ": " << e.what();
  }
}

void FrameSources::stop() {
  std::lock_guard lock(mutex_);
  stopped_ = true;
  if (capture_) capture_->stop();
  if (scene_) scene_->stop();
}

std::uint64_t FrameSources::captured() const {
  std::lock_guard lock(mutex_);
  return capture_ ? capture_->captured() : 0;
}

nlohmann::json FrameSources::status() const {
  std::lock_guard lock(mutex_);
  nlohmann::json source;
  source["description"] = capture_ ? capture_->description() : "";
  source["state"] = capture_ ? to_string(capture_->state()) : "failed";
  const std::string err = capture_ ? capture_->error() : capture_error_;
  source["error"] = err.empty() ? nlohmann::json(nullptr) : nlohmann::json(err);
  source["captured"] = capture_ ? capture_->captured() : 0;
  if (scene_) source["scene"] = scene_->status();
  return source;
}

}  // namespace minder::server
