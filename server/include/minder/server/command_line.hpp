// minderd's command line. Flags become a config layer (they override the config file) plus the
// few things that are not config (--config, --help, --version). Pure; throws ConfigError with
// the flag as the key for a bad or unknown flag.
#pragma once

#include <nlohmann/json.hpp>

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
};

[[nodiscard]] CommandLine parse_command_line(const std::vector<std::string>& args);
[[nodiscard]] std::string usage();

}  // namespace minder::server
