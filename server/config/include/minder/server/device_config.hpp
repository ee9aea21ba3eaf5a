// The "devices" config section (schema: server/config/schema/devices.json) as hw::DevicesConfig,
// and the JSON views of the device snapshots served by GET /api/v1/devices[/{name}].
// Pure functions; the snapshot readers only call hw::Devices' thread-safe getters.
#pragma once

#include <optional>
#include <string_view>

#include <nlohmann/json.hpp>

#include <minder/hardware/devices.hpp>

namespace minder::server {

// Each of ptz / laser / motors / sonar absent (or null) = no such device; missing keys take the
// schema defaults (a null default, such as "baud", keeps the device's own). Unknown keys, wrong types, out-of-range values, unknown names and left_channel ==
// right_channel throw ConfigError naming the dotted key ("devices.motors.left_channel").
[[nodiscard]] hw::DevicesConfig devices_config_from_json(const nlohmann::json& devices_section);

[[nodiscard]] nlohmann::json to_json(const hw::LinkState& s);
[[nodiscard]] nlohmann::json to_json(const hw::PtzStatus& s);
[[nodiscard]] nlohmann::json to_json(const hw::LaserStatus& s);
[[nodiscard]] nlohmann::json to_json(const hw::WheelCommands& c);
[[nodiscard]] nlohmann::json to_json(const hw::SonarSectors& s);
[[nodiscard]] nlohmann::json to_json(const hw::SafetyStatus& s);

// GET /api/v1/devices: {"devices": [<link state>…], "safety": {…}}.
[[nodiscard]] nlohmann::json devices_to_json(const hw::Devices& devices);
// GET /api/v1/devices/{name}: {"link": <link state>, "<name>": <details>}; nullopt = no such device (404).
[[nodiscard]] std::optional<nlohmann::json> device_to_json(const hw::Devices& devices, std::string_view name);

}  // namespace minder::server
