// Comparing a replay's messages with an expected JSON-lines file (minder-eval replay --expect).
//
// Messages are grouped by frame (`seq`) and paired within a frame by type and track (`track_id`,
// else order). Paired messages are compared field by field, exactly except for numbers:
//   box / ellipse fields (`box`, `center`, `axes`, detections) within `box_px` pixels,
//   `t` within `time_s` seconds and `*_ms` fields within time_s·1000 ms,
//   angles (`yaw`, `pitch`, `roll`, `*_deg`) within `angle_deg` degrees,
//   any other number within `value` relative (of max(1, |a|, |b|)).
// A frame matches when every message in it matches and none is missing or extra.
// `commands_mismatched` counts frames whose control message's ptz or wheels part differs.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include <nlohmann/json.hpp>

namespace minder::server {

struct Tolerances {
  double box_px = 2.0;
  double time_s = 1e-3;
  double angle_deg = 0.5;
  double value = 1e-4;
};

struct ExpectReport {
  std::uint64_t frames = 0;   // frames in either output
  std::uint64_t matched = 0;
  nlohmann::json mismatches = nlohmann::json::array();  // the first kMaxListed: {"seq","type","path","expected","got"}
  std::uint64_t mismatch_count = 0;
  std::uint64_t identity_changes_expected = 0, identity_changes_got = 0;
  std::uint64_t commands_mismatched = 0;

  [[nodiscard]] bool ok() const { return mismatch_count == 0 && matched == frames; }
  [[nodiscard]] nlohmann::json to_json() const;
};

inline constexpr std::size_t kMaxListed = 20;

// Throws hw::RecordingError naming the file and the byte offset of a line that is not JSON.
[[nodiscard]] std::vector<nlohmann::json> read_json_lines(const std::filesystem::path& file);

[[nodiscard]] ExpectReport compare_messages(const std::vector<nlohmann::json>& expected,
                                            const std::vector<nlohmann::json>& got, const Tolerances& tol = {});

}  // namespace minder::server
