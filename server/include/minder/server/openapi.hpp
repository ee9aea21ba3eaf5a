// The OpenAPI 3 document of minderd's API, served at GET /api/v1/openapi.json. It is written by
// hand in server/openapi/openapi.json and embedded at build time; tests keep it true (every route
// documented and every documented operation called with its documented statuses).
// Thread-safe (parsed once, then read-only).
#pragma once

#include <minder/api/router.hpp>

#include <nlohmann/json.hpp>

namespace minder::server {

// The parsed document, with info.version set to this build's version. Throws std::runtime_error
// if the embedded text is not valid JSON (a build defect).
[[nodiscard]] const nlohmann::json& openapi_document();

// Lets each operation of `router` take a body only in the media types its requestBody lists (an
// operation without one takes no body).
void accept_documented_bodies(api::Router& router);

}  // namespace minder::server
