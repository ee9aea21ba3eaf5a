// Lockstep replay of a recording, as minder-eval replay runs it: every frame, in order, through a
// pipeline built from the recorded config (seeded, as configured), recognising with the recorded
// gallery snapshots from the frames the live run switched models on (none in a version 1
// recording: nobody enrolled; RecordedGallery), the control loop answered from each frame's
// recorded device view, through the live frame path (FramePath), every frame handed to `sink`
// (RecordedMessages: those of the recorded topics). Nothing reads the wall clock except the
// optional pacing, so the same recording and config give the same messages, byte for byte, every
// run.
//
// `config_overrides` is an RFC 7386 merge patch applied on top of the recorded config (e.g. a
// different detector), validated like any config. Throws hw::RecordingError for a frame that
// cannot be decoded, ConfigError for a config that does not validate.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <utility>

#include <nlohmann/json.hpp>

#include <minder/hardware/record/replay_byte_port.hpp>
#include <minder/server/config/config.hpp>
#include <minder/server/frame_sink.hpp>
#include <minder/server/replay/recording.hpp>

namespace minder::server {

struct ReplayOptions {
  hw::ReplayPacing pacing = hw::ReplayPacing::as_fast_as_possible;
  nlohmann::json config_overrides = nlohmann::json::object();
};

struct ReplaySummary {
  std::uint64_t frames = 0;
  // Device questions the replayed control loop asked that the recorded one did not (0 when the
  // replay took the recorded path).
  std::uint64_t device_divergences = 0;
};

// The sink of a replay's output: each message of the recorded topics (tracks, identity,
// attention, control), in order, to `each`.
class RecordedMessages final : public FrameSink {
 public:
  explicit RecordedMessages(std::function<void(const nlohmann::json& message)> each) : each_(std::move(each)) {}
  void on_frame(const ProcessedFrame& frame) override;
  [[nodiscard]] std::uint64_t count() const { return count_; }

 private:
  std::function<void(const nlohmann::json&)> each_;
  std::uint64_t count_ = 0;
};

// The recorded config with the settings that only mattered on the recording machine (listen
// address, data directory) reset, overrides applied, validated, completed with defaults and read.
[[nodiscard]] std::shared_ptr<const Config> replay_config(const Recording& recording, const nlohmann::json& overrides);

ReplaySummary replay_recording(const Recording& recording, const ReplayOptions& options, FrameSink& sink);

}  // namespace minder::server
