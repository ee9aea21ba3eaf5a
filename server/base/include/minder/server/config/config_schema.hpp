// The config schema: one JSON Schema fragment per top-level key, server/config/schema/<key>.json,
// embedded in the binary at build time. It is the one description of every config key (type,
// bounds, enum, default, description); the validator, the defaults, SectionReader and the
// generated reference (docs/configuration.md) all read it. Thread-safe (built once, then read-only).
#pragma once

#include <nlohmann/json.hpp>

namespace minder::server {

// The whole schema, {"type":"object","properties":{<key>: <fragment>, …}, …}. Throws ConfigError
// (naming the fragment) on first use if a fragment is not valid JSON: a build defect.
[[nodiscard]] const nlohmann::json& config_schema();

}  // namespace minder::server
