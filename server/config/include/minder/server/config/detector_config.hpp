// The "detector" config section (schema: server/config/schema/detector.json) as the core's
// DetectorParams. Pure and thread-safe.
#pragma once

#include <minder/core/detect/params.hpp>

#include <nlohmann/json.hpp>

namespace minder::server {

// Missing keys take the schema defaults. An unknown key, a wrong type, a value out of range
// or an unknown name throws ConfigError with the dotted key ("detector.method",
// "detector.haar.scale_factor"). File existence is not checked here: the factory does that.
[[nodiscard]] core::DetectorParams detector_params_from_json(const nlohmann::json& section);

}  // namespace minder::server
