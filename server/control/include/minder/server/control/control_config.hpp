// The "control" config section (schema: server/config/schema/control.json) to ControlParams.
// Missing keys take the schema defaults. Throws ConfigError naming the dotted key
// ("control.pd.pan_kp") of a wrong type, an out-of-range value, an unknown name or key.
// Pure; thread-safe.
#pragma once

#include <nlohmann/json.hpp>

#include <minder/server/control/control_loop.hpp>

namespace minder::server {

[[nodiscard]] ControlParams parse_control_config(const nlohmann::json& control);

}  // namespace minder::server
