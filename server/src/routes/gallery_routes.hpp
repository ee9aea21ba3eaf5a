// Internal: what the routes over the gallery (people, strangers) share: JSON of a person, body
// and path-parameter checks, gallery errors as API errors, and running gallery work on the
// gallery's background queue.
#pragma once

#include "routes.hpp"

#include <set>
#include <string>

namespace minder::server::gallery_routes {

[[nodiscard]] nlohmann::json person_json(const gallery::PersonRecord& p);
[[nodiscard]] ApiError bad_field(const std::string& field, const std::string& why);
[[nodiscard]] ApiError from_gallery(const gallery::GalleryError& e);
// The positive integer path parameter `name`; 404 for anything else.
[[nodiscard]] std::int64_t id_param(const Request& req, const char* name);
// A JSON object body whose keys are all in `allowed` (400 otherwise).
[[nodiscard]] nlohmann::json object_body(const Request& req, const std::set<std::string>& allowed);
// The "role" field: master or known; empty when absent.
[[nodiscard]] std::optional<core::Role> role_field(const nlohmann::json& body);
// The required "name" field: a string of 1 to 64 characters.
[[nodiscard]] std::string name_field(const nlohmann::json& body);
// Runs `work` on `queue` and replies with its response or its error; when the queue is full,
// replies at once 503 gallery_busy with Retry-After: 1, and nothing is done.
void on_queue(BackgroundQueue& queue, api::Reply reply, std::function<Response()> work);
[[nodiscard]] Response no_content();

}  // namespace minder::server::gallery_routes
