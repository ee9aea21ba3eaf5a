// What `minderd --replay DIR` runs on instead of the robot: the recorded frames as a frame source
// and the recorded serial bytes behind every device (ReplayBytePort), on the recording's timeline.
// Unlike minder-eval replay this is the live server (latest-frame-wins, real drivers and timers),
// for watching a session on the dashboard; its output is not lockstep-deterministic.
#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>

#include <minder/core/source/frame_source.hpp>
#include <minder/hardware/devices.hpp>
#include <minder/hardware/record/replay_byte_port.hpp>
#include <minder/core/recognize/model_holder.hpp>
#include <minder/server/replay/recorded_gallery.hpp>
#include <minder/server/replay/recording.hpp>
#include <minder/server/scratch_directory.hpp>

namespace minder::server {

// Frames in order with their recorded seq and t, paced by the recorded times (or unpaced);
// `on_end` runs (on the capture thread) when the last one has been handed out.
[[nodiscard]] std::unique_ptr<core::FrameSource> recording_frame_source(std::shared_ptr<const Recording> recording,
                                                                        hw::ReplayPacing pacing, std::function<void()> on_end);

// Replaces every recorded device's port with its recording (through `hooks.port_hook`). A "sim"
// driver becomes the real driver of the protocol it simulated (no simulator is started); a
// configured device with no recorded link stays as configured.
void use_recorded_links(hw::DevicesConfig& devices, hw::DeviceHooks& hooks, const Recording& recording,
                        hw::ReplayPacing pacing, std::chrono::steady_clock::time_point origin);

// Who minderd --replay recognises and where its enrolments go: the recording's gallery snapshots,
// stored into `models` (the holder the frame processor reads) by advance_to(seq) on the
// perception strand before each frame, and a throw-away directory for the enrolment's gallery
// database, removed with the object, so the user's gallery is never opened. What the enrolment
// trains is never used for recognition: the replay reproduces the recording.
// Throws hw::RecordingError for a model file that does not deserialise (a start-up error).
struct ReplayIdentities {
  explicit ReplayIdentities(const Recording& recording) : gallery(recording.gallery), scratch("minder-replay-gallery") {}
  void advance_to(std::uint64_t seq) { gallery.advance_to(seq, *models); }
  [[nodiscard]] std::filesystem::path enrolment_database() const { return scratch.path() / "gallery.sqlite"; }

  RecordedGallery gallery;
  std::shared_ptr<core::recognize::ModelHolder> models = std::make_shared<core::recognize::ModelHolder>();
  ScratchDirectory scratch;
};

}  // namespace minder::server
