// Reading a recording (record/recording_format.hpp). open_recording() checks the whole directory
// up front — the manifest and its version, every frame index line, that every frame file exists,
// every link log, the gallery snapshots and that their model files exist — and throws hw::RecordingError naming the file and the byte offset of the first
// problem (a truncated index line, a torn link record, a manifest that is not JSON). A frame whose
// file exists but does not decode is reported the same way when it is loaded.
// A recording whose manifest is not "complete" (its recorder was killed) is read up to its last
// complete frame: a cut last index line, cut trailing frame images and a torn last link record
// are left out; anything else is still an error.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/core/mat.hpp>

#include <minder/hardware/record/link_log.hpp>
#include <minder/server/record/gallery_snapshots.hpp>

namespace minder::server {

struct RecordedFrame {
  std::uint64_t seq = 0;
  double t = 0.0;          // the source's frame time
  std::int64_t t_ns = 0;   // recording clock when it was processed
  std::filesystem::path file;
  nlohmann::json devices;  // the control loop's device view, or null
};

struct Recording {
  std::filesystem::path dir;
  nlohmann::json manifest;
  nlohmann::json config;  // the effective config of the recorded run
  std::vector<RecordedFrame> frames;
  std::vector<hw::LinkLog> links;
  // The recognition models of the live run by the frame they apply from; empty in a version 1
  // recording (or when the live run recorded no frame).
  std::vector<GallerySnapshot> gallery;
  std::filesystem::path messages;  // what the live run produced (may be absent on disk)
};

[[nodiscard]] Recording open_recording(const std::filesystem::path& dir);
[[nodiscard]] cv::Mat load_frame(const RecordedFrame& frame);

}  // namespace minder::server
