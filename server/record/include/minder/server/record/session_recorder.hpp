// SessionRecorder — writes a recording (record/recording_format.hpp) while minderd runs: the
// manifest with the effective config and version at start, every processed frame with its device
// view and the messages of the recorded topics it produced (frame_messages.hpp: the broadcast
// ones), the recognition model whenever a frame is the first to use one (gallery_snapshots.hpp),
// and (through port_hook) every serial byte. finish() marks
// the manifest complete; a recording cut short by a crash keeps its frames and says
// "complete": false.
//
// Thread-safety: on_frame() from the perception strand only; port_hook()'s openers and the link
// writers from any strand; finish() once, after the last on_frame().
#pragma once

#include <atomic>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <minder/core/types.hpp>
#include <minder/hardware/devices.hpp>
#include <minder/hardware/record/link_log.hpp>
#include <minder/server/record/device_view.hpp>
#include <minder/server/record/gallery_snapshots.hpp>
#include <minder/server/frame_messages.hpp>

namespace minder::server {

struct RecordOptions {
  std::filesystem::path dir;     // created; must not exist or be empty
  std::string encoding = "jpeg";  // "jpeg" | "png" (lossless: a replay reproduces the live run exactly)
  int jpeg_quality = 95;
  std::uint64_t max_frames = 0;   // 0 = until stopped
};

class SessionRecorder {
 public:
  // Throws std::runtime_error naming the directory when it cannot be used.
  SessionRecorder(RecordOptions options, const nlohmann::json& effective_config);
  ~SessionRecorder();

  // For hw::DevicesConfig::port_hook: every port of `device` records to links/DEVICE.mlink.
  [[nodiscard]] hw::PortHook port_hook();
  // The control loop's devices, wrapped so each frame's view is recorded.
  [[nodiscard]] std::shared_ptr<ControlDevices> wrap(std::shared_ptr<ControlDevices> live);

  // `outcome`: the frame's FrameOutcome (its new_model is stored as a gallery snapshot);
  // `messages`: its stream messages (FrameMessages), of which those of the recorded topics are
  // stored. Returns false once max_frames frames are recorded (the frame is not recorded then).
  bool on_frame(const core::Frame& frame, const FrameOutcome& outcome, const std::vector<StreamMessage>& messages);
  void finish();
  [[nodiscard]] std::uint64_t frames() const { return frames_.load(); }

 private:
  void write_manifest(bool complete);
  std::int64_t now_ns() const;

  RecordOptions options_;
  nlohmann::json manifest_;
  std::chrono::steady_clock::time_point origin_;
  std::mutex links_mu_;
  std::map<std::string, std::shared_ptr<hw::LinkLogWriter>> links_;
  std::atomic<std::shared_ptr<RecordingDeviceView>> view_;  // replaced when the devices restart
  std::ofstream index_, messages_out_;
  GallerySnapshotWriter gallery_;
  std::atomic<std::uint64_t> frames_{0};
  bool finished_ = false;
};

}  // namespace minder::server
