// The "source" config section (schema: server/config/schema/source.json): the main camera.
// Pure and thread-safe.
#pragma once

#include <minder/core/source/frame_source.hpp>

#include <nlohmann/json.hpp>

#include <string>

namespace minder::server {

struct SourceConfig {
  std::string spec = "sim";  // a source spec (core::parse_source_spec), or the simulated robot's
  bool loop = true;          // for a file or image source, unless the spec says ?loop= itself

  bool operator==(const SourceConfig&) const = default;
};

// Missing keys take the schema defaults. Throws ConfigError naming the dotted key of a wrong
// type or an unknown key, and a spec that is neither the simulated robot's nor one that parses
// ("source.spec").
[[nodiscard]] SourceConfig parse_source_config(const nlohmann::json& source);

// Whether the spec asks for the simulated robot (sim::is_sim_source).
[[nodiscard]] bool simulated(const SourceConfig& source);

// The camera, file or image source to open, source.loop applied. Throws std::invalid_argument
// for the simulated robot's spec (the rig opens that one).
[[nodiscard]] core::SourceSpec frame_source_spec(const SourceConfig& source);

}  // namespace minder::server
