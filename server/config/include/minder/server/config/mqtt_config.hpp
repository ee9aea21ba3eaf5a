// The "mqtt" config section (schema: server/config/schema/mqtt.json) to the bridge's params;
// nullopt when mqtt.url is null (no bridge). A null robot_id is the host name. Throws
// ConfigError naming the dotted key ("mqtt.url") of a wrong type, an out-of-range value, an
// unknown key, a URL that is not mqtt(s)://HOST[:PORT], TLS files for a plain mqtt:// broker,
// a password without a user name, or a client certificate without its key.
// Pure apart from reading the host name; thread-safe.
#pragma once

#include <minder/mqtt/bridge_params.hpp>

#include <nlohmann/json.hpp>

#include <optional>

namespace minder::server {

[[nodiscard]] std::optional<mqtt::BridgeParams> parse_mqtt_config(const nlohmann::json& section);

}  // namespace minder::server
