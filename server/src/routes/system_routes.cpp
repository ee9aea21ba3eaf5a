#include "routes.hpp"

#include <minder/server/config/schema.hpp>
#include <minder/server/config_error.hpp>

#include <boost/asio/post.hpp>

#include <cerrno>
#include <system_error>

namespace minder::server {

nlohmann::json redacted_config(nlohmann::json config) {
  for (const auto& [section, key] : {std::pair{"api", "token"}, {"api", "read_token"}, {"mqtt", "password"}})
    if (config.contains(section) && config[section].contains(key) && !config[section][key].is_null())
      config[section][key] = "***";
  return config;
}

namespace {

// ?since=N of the paged logs (events, audit): 0 when absent.
std::uint64_t since_query(const Request& req) {
  const auto it = req.query.find("since");
  if (it == req.query.end()) return 0;
  try {
    std::size_t used = 0;
    const auto since = std::stoull(it->second, &used);
    if (used != it->second.size() || it->second.front() == '-') throw std::invalid_argument("since");
    return since;
  } catch (const std::exception&) {
    throw ApiError(http::status::bad_request, "bad_query", "since must be a non-negative integer", "since");
  }
}

// The patch is not applied when its file cannot be written (ConfigStore persists first).
ApiError config_not_saved(const std::system_error& e) {
  const std::string what = std::string("config not saved, nothing changed (") + e.what() + ")";
  if (e.code().category() == std::generic_category()) switch (e.code().value()) {
      case ENOSPC:
      case EDQUOT:
      case EFBIG: return storage_fault(StorageFault::full, what);
      case EROFS:
      case EACCES:
      case EPERM:
      case EIO: return storage_fault(StorageFault::unavailable, what);
      default: break;
    }
  return ApiError(http::status::internal_server_error, "config_not_saved", what);
}

}  // namespace

void add_system_routes(api::Router& router, const AppServices& s) {
  router.add_sync(http::verb::get, "/api/v1/health", Access::open,
                  [h = s.health](const Request&) { return Response::json(h()); });
  router.add_sync(http::verb::get, "/api/v1/status", Access::read,
                  [st = s.status](const Request&) { return Response::json(st()); });
  router.add_sync(http::verb::get, "/api/v1/tracks", Access::read,
                  [t = s.tracks](const Request&) { return Response::json(t()); });
  router.add_sync(http::verb::get, "/api/v1/attention", Access::read,
                  [a = s.attention](const Request&) { return Response::json(a()); });
  router.add_sync(http::verb::get, "/api/v1/events", Access::read,
                  [e = s.events_since](const Request& req) { return Response::json(e(since_query(req))); });
  router.add_sync(http::verb::get, "/api/v1/audit", Access::write,
                  [a = s.audit_since](const Request& req) { return Response::json(a(since_query(req))); });
  router.add_sync(http::verb::get, "/api/v1/config", Access::read,
                  [&cfg = s.config](const Request&) { return Response::json(redacted_config(cfg.get())); });
  router.add_sync(http::verb::get, "/api/v1/config/schema", Access::read,
                  [](const Request&) { return Response::json(config_schema()); });

  router.add(http::verb::patch, "/api/v1/config", Access::write,
             [&cfg = s.config, control = s.control](Request req, api::Reply reply) {
               if (req.content_type == "application/merge-patch+json") req.content_type = "application/json";
               const nlohmann::json patch = req.json_body();
               // Persisting means an fsync: done off the I/O thread.
               boost::asio::post(control, [&cfg, patch, reply] {
                 try {
                   const auto r = cfg.patch(patch);
                   reply(Response::json({{"config", redacted_config(r.config)},
                                         {"changed", r.changed},
                                         {"restart_required", r.restart_required}}));
                 } catch (const ConfigError& e) {
                   const std::string what = e.what();
                   const std::string reason = e.key.empty() ? what : what.substr(e.key.size() + 2);
                   reply(Response::error(ApiError(http::status::bad_request, "invalid_config",
                                                  e.key.empty() ? reason : e.key + ": " + reason,
                                                  e.key.empty() ? std::nullopt : std::optional<std::string>(e.key))));
                 } catch (const std::system_error& e) {
                   reply(Response::error(config_not_saved(e)));
                 } catch (const std::exception& e) {
                   reply(Response::error(ApiError(http::status::internal_server_error, "config_not_saved", e.what())));
                 }
               });
             });
}

}  // namespace minder::server
