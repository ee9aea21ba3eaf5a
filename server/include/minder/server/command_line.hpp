// minderd's command line. Flags become a config layer (they override the config file) plus the
// few things that are not config (--config, --help, --version). Pure; throws ConfigError with
// the flag as the key for a bad or unknown flag.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace minder::server {

struct CommandLine {
  std::optional<std::filesystem::path> config_file;
  nlohmann::json config_layer = nlohmann::json::object();
  bool help = false;
  bool version = false;
  std::optional<std::filesystem::path> record;   // --record DIR
  std::string record_format = "jpeg";             // --record-format jpeg|png
  std::uint64_t record_frames = 0;               // --record-frames N (0 = until stopped)
  std::optional<std::filesystem::path> replay;   // --replay DIR
  bool replay_fast = false;                      // --replay-speed asap (default: recorded)
};

[[nodiscard]] CommandLine parse_command_line(const std::vector<std::string>& args);
[[nodiscard]] std::string usage();

}  // namespace minder::server
