// The recording format (version 2), shared by the recorder and the reader. A recording is a
// directory:
//
//   manifest.json     {"format":"minder-recording","format_version":2,"minder_version","created_utc",
//                      "complete":bool,"frame_count","frames":{"encoding":"jpeg"|"png","jpeg_quality",
//                      "index":"frames.jsonl"},"links":[{"device","file"}],"messages":"messages.jsonl",
//                      "gallery":"gallery.jsonl","config":{the effective config}}
//   frames.jsonl      one line per processed frame: {"seq","t","t_ns","file","devices"}; `t` is the
//                     source's frame time, `t_ns` the recording clock when the frame was processed,
//                     `devices` the control loop's device view (record/device_view.hpp) or null
//   frames/NNNNNN.jpg|png   the frames, in order
//   links/DEVICE.mlink      every byte on that serial link, both directions (hardware/record/link_log.hpp)
//   gallery.jsonl, gallery/   the recognition models the live run used, from which frame on
//                     (record/gallery_snapshots.hpp)
//   messages.jsonl    what the live run broadcast on the recorded topics (frame_messages.hpp), the expected output
//                     of a lossless replay
//
// Version 1 is version 2 without the gallery: it is still read, and replays with nobody enrolled.
#pragma once

namespace minder::server::recording {

inline constexpr const char* kFormat = "minder-recording";
inline constexpr int kFormatVersion = 2;
inline constexpr int kOldestReadableVersion = 1;  // version 1: no gallery
inline constexpr const char* kManifest = "manifest.json";
inline constexpr const char* kFrameIndex = "frames.jsonl";
inline constexpr const char* kMessages = "messages.jsonl";
inline constexpr const char* kFramesDir = "frames";
inline constexpr const char* kLinksDir = "links";
inline constexpr const char* kGalleryIndex = "gallery.jsonl";
inline constexpr const char* kGalleryDir = "gallery";

}  // namespace minder::server::recording
