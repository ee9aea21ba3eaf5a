// Checks a config that the schema alone cannot express (a source spec that parses, a listen
// address that is an IP, a token when listening beyond loopback). Run by read_config after the
// sections' readers. Throws ConfigError naming the key. Pure; thread-safe.
#pragma once

#include <nlohmann/json.hpp>

namespace minder::server {

void check_semantics(const nlohmann::json& config);

}  // namespace minder::server
