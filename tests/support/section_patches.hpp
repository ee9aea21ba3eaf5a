// One patch per top-level section of the config schema, each changing a value its reader reads,
// for the tests of typed differences and of what a change re-applies. A test asks for the patch
// of every section the schema has, so a section added to the schema without a patch here fails.
#pragma once

#include <nlohmann/json.hpp>

#include <map>
#include <optional>
#include <string>

namespace minder::test {

[[nodiscard]] inline const std::map<std::string, nlohmann::json>& section_patches() {
  static const std::map<std::string, nlohmann::json> patches = {
      {"api", {{"io_threads", 2}}},
      {"attention", {{"fit_interval", 3}}},
      {"control", {{"follow_nearest", true}}},
      {"data_dir", "/tmp/minder-section-patch"},
      {"detector", {{"haar", {{"min_neighbors", 5}}}}},
      {"devices", {{"link", {{"backoff_max_ms", 3000}}}}},
      {"log_level", "warn"},
      {"mqtt", {{"url", "mqtt://127.0.0.1:1883"}}},
      {"people", {{"gate_deg", 12.0}}},
      {"recognition", {{"vote", {{"window", 7}}}}},
      {"sim", {{"seed", 2}}},
      {"source", {{"loop", false}}},
      {"stream", {{"jpeg_quality", 60}}},
      {"tracker", {{"full_detect_interval", 5}}},
  };
  return patches;
}

// The patch of the schema's section `key`, nullopt when there is none.
[[nodiscard]] inline std::optional<nlohmann::json> section_patch(const std::string& key) {
  const auto it = section_patches().find(key);
  if (it == section_patches().end()) return std::nullopt;
  return nlohmann::json{{key, it->second}};
}

}  // namespace minder::test
