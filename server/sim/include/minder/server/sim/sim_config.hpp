// The "sim" config section (schema: server/config/schema/sim.json). Missing keys take the
// schema defaults. Throws ConfigError naming the dotted key ("sim.scenario"). Pure; thread-safe.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include <minder/server/sim/sim_frame_source.hpp>

namespace minder::server::sim {

struct SimConfig {
  std::string scenario = "follow";
  unsigned seed = 1;
  SimCameraParams camera{};  // camera.seed = seed

  bool operator==(const SimConfig&) const = default;
};

[[nodiscard]] SimConfig parse_sim_config(const nlohmann::json& sim);

}  // namespace minder::server::sim
