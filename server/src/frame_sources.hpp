#pragma once
// The main camera's capture and the scene camera's watcher (Afroze & Hoque's second camera), each
// replaced whenever its config section changes; their state for /api/v1/status and the metrics.
// Thread-safe: every member may be called from any thread; one mutex orders the replacements,
// stop() and the readers.
#include <minder/server/config/attention_config.hpp>
#include <minder/server/config/source_config.hpp>
#include <minder/server/frame_capture.hpp>
#include <minder/server/replay/recording.hpp>
#include <minder/server/scene_watcher.hpp>
#include <minder/server/sim/sim_rig.hpp>

#include <minder/core/attention/object_registry.hpp>
#include <minder/hardware/record/replay_byte_port.hpp>

#include <nlohmann/json.hpp>

#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

namespace minder::server {

class FrameSources {
 public:
  // --replay: the recorded frames replace whatever the source section names; `on_end` runs (on
  // the capture thread) once the last one has been handed out.
  struct Replay {
    std::shared_ptr<const Recording> recording;
    hw::ReplayPacing pacing = hw::ReplayPacing::recorded;
    std::function<void()> on_end;
  };

  // `on_frame` gets every captured frame, on the capture thread; scene detections go to `objects`.
  FrameSources(std::optional<Replay> replay, FrameCapture::Sink on_frame,
               std::shared_ptr<core::attention::ObjectRegistry> objects);

  // Stops the running capture and starts one on the replay, else on `rig`'s camera when the
  // source is the simulated robot and `rig` is set, else on the source spec. A source that
  // cannot be opened is logged and reported by status(); nothing after stop().
  void start_capture(const SourceConfig& source, const std::shared_ptr<sim::SimRig>& rig);
  // Stops the scene watcher and starts one on attention.camera, if set (failures are logged). It
  // feeds the object list (GET /api/v1/objects) even while the attention stage itself is off.
  void start_scene(const AttentionConfig& attention);
  // Stops both for good: no capture starts after it.
  void stop();

  // Frames the main capture has handed out.
  [[nodiscard]] std::uint64_t captured() const;
  // The status document's "source" object, without its "spec": description, state, error,
  // captured and, with a scene camera, "scene".
  [[nodiscard]] nlohmann::json status() const;

 private:
  const std::optional<Replay> replay_;
  const FrameCapture::Sink on_frame_;
  const std::shared_ptr<core::attention::ObjectRegistry> objects_;
  mutable std::mutex mutex_;
  bool stopped_ = false;
  std::unique_ptr<FrameCapture> capture_;
  std::string capture_error_;
  std::unique_ptr<SceneWatcher> scene_;
};

}  // namespace minder::server
