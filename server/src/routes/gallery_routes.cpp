#include "gallery_routes.hpp"

#include <minder/server/stream_messages.hpp>


namespace minder::server::gallery_routes {

using gallery::GalleryError;
using nlohmann::json;

json person_json(const gallery::PersonRecord& p) {
  return {{"id", p.id}, {"name", p.name}, {"role", to_string(p.role)}, {"created", p.created}, {"samples", p.samples}};
}

ApiError bad_field(const std::string& field, const std::string& why) {
  return ApiError(http::status::bad_request, "invalid_field", field + ": " + why, field);
}

ApiError from_gallery(const GalleryError& e) {
  switch (e.kind) {
    case GalleryError::Kind::not_found: return ApiError(http::status::not_found, "not_found", e.what());
    case GalleryError::Kind::conflict: return ApiError(http::status::conflict, "conflict", e.what());
    case GalleryError::Kind::invalid: return ApiError(http::status::bad_request, "invalid_field", e.what());
    case GalleryError::Kind::storage_full: return storage_fault(StorageFault::full, e.what());
    case GalleryError::Kind::storage_unavailable: return storage_fault(StorageFault::unavailable, e.what());
    case GalleryError::Kind::storage: break;
  }
  return ApiError(http::status::internal_server_error, "storage", e.what());
}

std::int64_t id_param(const Request& req, const char* name) {
  const std::string& v = req.params.at(name);
  try {
    std::size_t used = 0;
    const long long id = std::stoll(v, &used);
    if (used == v.size() && id > 0) return id;
  } catch (const std::exception&) {
  }
  throw ApiError(http::status::not_found, "not_found", std::string("no such ") + name + " '" + v + "'");
}

json object_body(const Request& req, const std::set<std::string>& allowed) {
  const json body = req.json_body();
  if (!body.is_object()) throw ApiError(http::status::bad_request, "bad_json", "the body must be a JSON object");
  for (const auto& [k, v] : body.items())
    if (!allowed.count(k)) throw bad_field(k, "unknown field");
  return body;
}

std::optional<core::Role> role_field(const json& body) {
  if (!body.contains("role")) return std::nullopt;
  if (body["role"] == "master") return core::Role::master;
  if (body["role"] == "known") return core::Role::known;
  throw bad_field("role", "must be \"master\" or \"known\"");
}

std::string name_field(const json& body) {
  if (!body.contains("name") || !body["name"].is_string()) throw bad_field("name", "is required and must be a string");
  const std::string name = body["name"];
  if (name.empty() || name.size() > 64) throw bad_field("name", "must be 1 to 64 characters");
  return name;
}

void on_queue(BackgroundQueue& queue, api::Reply reply, std::function<Response()> work) {
  auto shared_reply = std::make_shared<api::Reply>(std::move(reply));
  const bool queued = queue.try_post([shared_reply, work = std::move(work)] {
    auto& answer = *shared_reply;
    try {
      answer(work());
    } catch (const ApiError& e) {
      answer(Response::error(e));
    } catch (const GalleryError& e) {
      answer(Response::error(from_gallery(e)));
    } catch (const std::exception& e) {
      answer(Response::error(ApiError(http::status::internal_server_error, "internal", e.what())));
    }
  });
  if (queued) return;
  Response busy = Response::error(ApiError(http::status::service_unavailable, "gallery_busy",
                                           std::to_string(queue.capacity()) +
                                               " gallery requests are waiting already; try again shortly"));
  busy.headers.emplace_back("Retry-After", "1");
  (*shared_reply)(std::move(busy));
}

Response no_content() {
  Response r;
  r.status = http::status::no_content;
  r.content_type.clear();
  return r;
}

}  // namespace minder::server::gallery_routes
