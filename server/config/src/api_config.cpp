#include <minder/server/config/api_config.hpp>

#include <minder/server/config/section_reader.hpp>

#include <chrono>
#include <cstdlib>
#include <stdexcept>

namespace minder::server {

using nlohmann::json;

namespace {

// A token as given (plain or hashed), kept hashed; a value that starts like a hash but is none
// is refused rather than taken for a plain token.
void read_token(SectionReader& r, const char* key, std::optional<std::string>& out) {
  std::string given;
  r.nullable_string(key, given);
  out.reset();
  if (given.empty()) return;
  if (api::malformed_hashed_token(given)) r.fail(key, "a hashed token is \"sha256:\" and 64 lower-case hex digits");
  out = api::hashed_token(given);
}

}  // namespace

ApiConfig parse_api_config(const json& section) {
  ApiConfig a;
  SectionReader r(section, "api");
  std::string listen, web_root;
  r.string("listen", listen);
  try {
    a.listen = api::parse_endpoint(listen);
  } catch (const std::invalid_argument& e) {
    r.fail("listen", e.what());
  }
  read_token(r, "token", a.token);
  read_token(r, "read_token", a.read_token);
  r.nullable_string("web_root", web_root);
  if (!web_root.empty()) a.web_root = web_root;
  r.integer("io_threads", a.io_threads);
  auto& p = a.policy;
  r.integer("max_body_bytes", p.max_body_bytes);
  r.integer("max_connections", p.max_connections);
  r.integer("ws_queue_limit", p.ws_queue_limit);
  r.integer("ws_send_buffer_bytes", p.ws_send_buffer_bytes);
  double idle_s = 0;
  r.number("ws_idle_timeout_s", idle_s);
  p.ws_idle_timeout = std::chrono::milliseconds(static_cast<long long>(idle_s * 1000));
  r.number("rate_limit_per_s", p.rate_limit.per_s);
  r.integer("rate_limit_burst", p.rate_limit.burst);
  r.integer("max_json_depth", p.max_json_depth);
  r.integer("ws_max_message_bytes", p.ws_max_message_bytes);
  r.strings("cors_origins", p.cors_origins);
  r.strings("allowed_hosts", p.allowed_hosts);
  r.finish();
  const auto write_token = effective_token(a);
  // Beyond loopback anyone on the network could watch the camera and drive the motors.
  if (!api::is_loopback(a.listen.address()) && !write_token)
    r.fail("listen", "listening on " + a.listen.address().to_string() + " (not loopback) needs api.token or MINDER_TOKEN to be set");
  if (a.read_token) {
    // A viewer token alone would leave nobody able to change anything.
    if (!write_token) r.fail("read_token", "a read token needs api.token or MINDER_TOKEN (the write token) as well");
    if (api::configured_digest(*a.read_token) == api::configured_digest(*write_token))
      r.fail("read_token", "must differ from the write token (api.token or MINDER_TOKEN)");
  }
  return a;
}

StreamConfig parse_stream_config(const json& section) {
  StreamConfig s;
  SectionReader r(section, "stream");
  r.number("max_frame_fps", s.max_frame_fps);
  r.integer("jpeg_quality", s.jpeg_quality);
  r.integer("max_frame_width", s.max_frame_width);
  r.finish();
  return s;
}

std::filesystem::path find_web_root(const std::optional<std::filesystem::path>& configured) {
  if (configured) return *configured;
  for (const char* candidate : {MINDER_SOURCE_WEB_ROOT, MINDER_INSTALLED_WEB_ROOT})
    if (std::filesystem::exists(std::filesystem::path(candidate) / "index.html")) return candidate;
  return MINDER_SOURCE_WEB_ROOT;
}

std::optional<std::string> effective_token(const ApiConfig& api) {
  if (const char* env = std::getenv("MINDER_TOKEN"); env && *env) return std::string(env);
  return api.token;
}

api::AccessRules access_rules(const ApiConfig& api, bool network) {
  const auto write = effective_token(api);
  return api::AccessRules(write, api.read_token, network);
}

api::ServerPolicy policy_from(const ApiConfig& api, const StreamConfig& stream) {
  api::ServerPolicy p = api.policy;
  p.max_frame_fps = stream.max_frame_fps;
  return p;
}

}  // namespace minder::server
