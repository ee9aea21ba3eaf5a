// What `minderd --replay DIR` runs on instead of the robot: the recorded frames as a frame source
// and the recorded serial bytes behind every device (ReplayBytePort), on the recording's timeline.
// Unlike minder-eval replay this is the live server (latest-frame-wins, real drivers and timers),
// for watching a session on the dashboard; its output is not lockstep-deterministic.
#pragma once

#include <chrono>
#include <functional>
#include <memory>

#include <minder/core/source/frame_source.hpp>
#include <minder/hardware/devices.hpp>
#include <minder/hardware/record/replay_byte_port.hpp>
#include <minder/server/replay/recording.hpp>

namespace minder::server {

// Frames in order with their recorded seq and t, paced by the recorded times (or unpaced);
// `on_end` runs (on the capture thread) when the last one has been handed out.
[[nodiscard]] std::unique_ptr<core::FrameSource> recording_frame_source(std::shared_ptr<const Recording> recording,
                                                                        hw::ReplayPacing pacing, std::function<void()> on_end);

// Replaces every recorded device's port with its recording. A "sim" driver becomes the real
// driver of the protocol it simulated (no simulator is started); a configured device with no
// recorded link stays as configured.
void use_recorded_links(hw::DevicesConfig& devices, const Recording& recording, hw::ReplayPacing pacing,
                        std::chrono::steady_clock::time_point origin);

}  // namespace minder::server
