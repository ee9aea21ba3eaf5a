// Afroze & Hoque's second camera: a capture thread on `attention.objects.scene_source` whose every
// `detect_every`-th frame runs the object detector and replaces the registry's detected objects
// (the registry keeps their ids stable across updates). The detector is cheap (Sobel and
// morphology), so it runs on the capture thread itself, never on an I/O thread or the
// perception strand.
//
// Thread-safety: construct, start and stop from one controlling thread; the accessors may be
// called from any thread. The registry is shared and thread-safe.
#pragma once

#include <minder/core/attention/object_detector.hpp>
#include <minder/core/attention/object_registry.hpp>
#include <minder/server/frame_capture.hpp>

#include <nlohmann/json.hpp>

#include <atomic>
#include <cstdint>
#include <memory>

namespace minder::server {

class SceneWatcher {
 public:
  SceneWatcher(std::unique_ptr<core::FrameSource> source, const core::attention::ObjectDetectorParams& params,
               int detect_every, std::shared_ptr<core::attention::ObjectRegistry> registry);

  void start() { capture_.start(); }
  void stop() { capture_.stop(); }

  [[nodiscard]] std::uint64_t frames() const { return capture_.captured(); }
  [[nodiscard]] std::uint64_t detections() const { return detections_.load(); }
  // {"description", "state", "error", "frames", "detections"} for /api/v1/status.
  [[nodiscard]] nlohmann::json status() const;

 private:
  void on_frame(const CapturedFrame& f);

  const core::attention::ObjectDetectorParams params_;
  const std::uint64_t every_;
  std::shared_ptr<core::attention::ObjectRegistry> registry_;
  std::uint64_t seen_ = 0;  // capture thread only
  std::atomic<std::uint64_t> detections_{0};
  FrameCapture capture_;  // last: its thread stops before the members it uses go
};

}  // namespace minder::server
