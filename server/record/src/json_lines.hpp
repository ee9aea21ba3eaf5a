// Reading the JSON-lines files of a recording (frames.jsonl, gallery.jsonl) with the byte offset
// of every line, so a bad line is reported where it is.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

namespace minder::server::recording {

// The whole file; throws hw::RecordingError(p, 0, "cannot open") when it cannot be read.
[[nodiscard]] std::string read_all(const std::filesystem::path& p);

// Calls `on_line(line, offset)` for every line of `file`, in order. `torn_tail`: the recorder was
// killed, so a last line without its newline is the write it was in the middle of, and is left
// out; otherwise it is an error. A line that is not JSON, and any json::exception `on_line`
// throws, becomes hw::RecordingError(file, offset, `what` + ": " + the reason).
void for_each_json_line(const std::filesystem::path& file, bool torn_tail, const std::string& what,
                        const std::function<void(const nlohmann::json& line, std::uint64_t offset)>& on_line);

// A file named by a recording's index (relative, inside `dir`); anything else is an error at
// `index`:`offset`.
[[nodiscard]] std::filesystem::path inside(const std::filesystem::path& dir, const std::filesystem::path& index,
                                           std::uint64_t offset, const std::string& rel);

}  // namespace minder::server::recording
