// The recording format (version 1), shared by the recorder and the reader. A recording is a
// directory:
//
//   manifest.json     {"format":"minder-recording","format_version":1,"minder_version","created_utc",
//                      "complete":bool,"frame_count","frames":{"encoding":"jpeg"|"png","jpeg_quality",
//                      "index":"frames.jsonl"},"links":[{"device","file"}],"messages":"messages.jsonl",
//                      "config":{the effective config}}
//   frames.jsonl      one line per processed frame: {"seq","t","t_ns","file","devices"}; `t` is the
//                     source's frame time, `t_ns` the recording clock when the frame was processed,
//                     `devices` the control loop's device view (record/device_view.hpp) or null
//   frames/NNNNNN.jpg|png   the frames, in order
//   links/DEVICE.mlink      every byte on that serial link, both directions (hardware/record/link_log.hpp)
//   messages.jsonl    what the live run broadcast on the recorded topics (frame_messages.hpp), the expected output
//                     of a lossless replay
#pragma once

namespace minder::server::recording {

inline constexpr const char* kFormat = "minder-recording";
inline constexpr int kFormatVersion = 1;
inline constexpr const char* kManifest = "manifest.json";
inline constexpr const char* kFrameIndex = "frames.jsonl";
inline constexpr const char* kMessages = "messages.jsonl";
inline constexpr const char* kFramesDir = "frames";
inline constexpr const char* kLinksDir = "links";

}  // namespace minder::server::recording
