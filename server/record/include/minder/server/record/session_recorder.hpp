// SessionRecorder — writes a recording (record/recording_format.hpp) while minderd runs: the
// manifest with the effective config and version at start, every processed frame with its device
// view and the messages of the recorded topics it produced (frame_messages.hpp: the broadcast
// ones), the recognition model whenever a frame is the first to use one (gallery_snapshots.hpp),
// and (through port_hook) every serial byte. finish() marks the manifest complete; a recording
// cut short by a crash keeps its frames and says "complete": false.
//
// A slow disk never slows the perception strand: on_frame() only takes the frame's device view
// and queues the frame; encoding and writing run on the recorder's own strand, one frame at a
// time, in order. At most `max_queued` frames wait; a frame beyond that is dropped whole (image,
// index line and messages) and counted (dropped(), the manifest's "dropped_frames"), and a replay
// of such a recording cannot reproduce the live run. Gallery snapshots are never dropped (a
// dropped frame's snapshot applies from the next recorded frame). A write error is logged and
// counted ("write_errors"); the recording goes on.
//
// Thread-safety: on_frame() from the perception strand only; port_hook()'s openers and the link
// writers from any strand; frames(), dropped() from any thread; finish() once, after the last
// on_frame(): it waits for the queued writes.
#pragma once

#include <atomic>
#include <functional>
#include <condition_variable>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <boost/asio/any_io_executor.hpp>
#include <boost/asio/strand.hpp>
#include <boost/asio/thread_pool.hpp>
#include <nlohmann/json.hpp>

#include <minder/common/shared_holder.hpp>
#include <minder/core/types.hpp>
#include <minder/hardware/devices.hpp>
#include <minder/hardware/record/link_log.hpp>
#include <minder/server/record/device_view.hpp>
#include <minder/server/record/gallery_snapshots.hpp>
#include <minder/server/frame_sink.hpp>

namespace minder::server {

struct RecordOptions {
  std::filesystem::path dir;     // created; must not exist or be empty
  std::string encoding = "jpeg";  // "jpeg" | "png" (lossless: a replay reproduces the live run exactly)
  int jpeg_quality = 95;
  std::uint64_t max_frames = 0;   // 0 = until stopped
  std::size_t max_queued = 64;    // frames waiting for the disk; a frame beyond them is dropped
  // Called once, on the first frame offered after max_frames were taken (the session is done).
  std::function<void()> on_full = {};
};

class SessionRecorder final : public FrameSink {
 public:
  // Throws std::runtime_error naming the directory when it cannot be used. The writes run on a
  // strand of `writer`, or of a thread of the recorder's own when it is not given (a given
  // executor must run until finish() returns).
  SessionRecorder(RecordOptions options, const nlohmann::json& effective_config,
                  std::optional<boost::asio::any_io_executor> writer = std::nullopt);
  ~SessionRecorder();

  // For hw::DeviceHooks::port_hook: every port of `device` records to links/DEVICE.mlink.
  [[nodiscard]] hw::PortHook port_hook();
  // The control loop's devices, wrapped so each frame's view is recorded.
  [[nodiscard]] std::shared_ptr<ControlDevices> wrap(std::shared_ptr<ControlDevices> live);

  // Queues the frame, its outcome's new_model (a gallery snapshot) and its messages of the
  // recorded topics. Once max_frames frames were taken (recorded or dropped) frames are not
  // recorded, and the first of them calls on_full.
  void on_frame(const ProcessedFrame& processed) override;
  void finish();
  [[nodiscard]] std::uint64_t frames() const { return frames_.load(); }  // written
  [[nodiscard]] std::uint64_t dropped() const { return dropped_.load(); }

 private:
  struct Queued;
  void write(const Queued& q);
  void write_manifest(bool complete);
  std::int64_t now_ns() const;

  RecordOptions options_;
  nlohmann::json manifest_;
  std::chrono::steady_clock::time_point origin_;
  std::mutex links_mu_;
  std::map<std::string, std::shared_ptr<hw::LinkLogWriter>> links_;
  common::SharedHolder<RecordingDeviceView> view_;  // replaced when the devices restart
  // The writer strand's: the files, the frame numbering.
  std::ofstream index_, messages_out_;
  GallerySnapshotWriter gallery_;
  std::atomic<std::uint64_t> frames_{0}, dropped_{0}, write_errors_{0};
  // The perception strand's: frames taken so far (recorded or dropped).
  std::uint64_t taken_ = 0;
  std::mutex queue_mu_;
  std::condition_variable drained_;
  std::size_t queued_ = 0;  // guarded by queue_mu_
  bool finished_ = false;
  std::unique_ptr<boost::asio::thread_pool> own_thread_;  // when no writer executor was given
  boost::asio::strand<boost::asio::any_io_executor> strand_;
};

}  // namespace minder::server
