#include <minder/server/api_settings.hpp>

#include <cstdlib>

namespace minder::server {

using nlohmann::json;

std::filesystem::path find_web_root(const json& configured) {
  if (!configured.is_null()) return configured.get<std::string>();
  for (const char* candidate : {MINDER_SOURCE_WEB_ROOT, MINDER_INSTALLED_WEB_ROOT})
    if (std::filesystem::exists(std::filesystem::path(candidate) / "index.html")) return candidate;
  return MINDER_SOURCE_WEB_ROOT;
}

std::optional<std::string> effective_token(const json& config) {
  if (const char* env = std::getenv("MINDER_TOKEN"); env && *env) return std::string(env);
  if (config["api"]["token"].is_null()) return std::nullopt;
  return config["api"]["token"].get<std::string>();
}

api::AccessRules access_rules(const json& config, bool network) {
  const auto write = effective_token(config);
  std::optional<std::string> read;
  if (!config["api"]["read_token"].is_null()) read = config["api"]["read_token"].get<std::string>();
  return api::AccessRules(write, read, network);
}

api::ServerPolicy policy_from(const json& c) {
  api::ServerPolicy p;
  p.max_body_bytes = c["api"]["max_body_bytes"].get<std::size_t>();
  p.max_connections = c["api"]["max_connections"].get<std::size_t>();
  p.ws_queue_limit = c["api"]["ws_queue_limit"].get<std::size_t>();
  p.ws_send_buffer_bytes = c["api"]["ws_send_buffer_bytes"].get<std::size_t>();
  p.ws_idle_timeout = std::chrono::milliseconds(static_cast<long long>(c["api"]["ws_idle_timeout_s"].get<double>() * 1000));
  p.max_frame_fps = c["stream"]["max_frame_fps"].get<double>();
  p.cors_origins = c["api"]["cors_origins"].get<std::vector<std::string>>();
  p.allowed_hosts = c["api"]["allowed_hosts"].get<std::vector<std::string>>();
  p.rate_limit = {c["api"]["rate_limit_per_s"].get<double>(), c["api"]["rate_limit_burst"].get<double>()};
  p.max_json_depth = c["api"]["max_json_depth"].get<std::size_t>();
  p.ws_max_message_bytes = c["api"]["ws_max_message_bytes"].get<std::size_t>();
  return p;
}

}  // namespace minder::server
