// The config schema: a JSON Schema (the subset below), assembled from one fragment per
// top-level key in server/config/schema/<key>.json and embedded in the binary at build time.
//
// Supported keywords: type (a name or an array of names: object, array, string, number,
// integer, boolean, null), properties, additionalProperties (false, or a schema for the extra
// values), required, enum, minimum, maximum, exclusiveMinimum, exclusiveMaximum, minLength,
// maxLength, pattern, items, minItems, maxItems, default, description, title, and the
// annotation "x-restart": true (a change takes effect after a restart). Unknown keys in a
// config object are rejected unless its schema sets additionalProperties. A string with a pattern
// is at most 4096 characters long.
//
// All functions are pure and thread-safe.
#pragma once

#include <minder/server/config/config_schema.hpp>

#include <nlohmann/json.hpp>

#include <string>

namespace minder::server {

// Throws ConfigError naming the dotted key of the first violation ("api.listen",
// "sim.people[2].height") and why.
void validate(const nlohmann::json& schema, const nlohmann::json& value, const std::string& path = "");

// `value` with every missing property that has a default filled in, recursively; objects
// without a default are created when their properties have defaults.
[[nodiscard]] nlohmann::json with_defaults(const nlohmann::json& schema, nlohmann::json value);

// The schema of the value at a dotted key path, or nullptr when the path is not in the schema.
[[nodiscard]] const nlohmann::json* schema_at(const nlohmann::json& schema, const std::string& dotted);

}  // namespace minder::server
