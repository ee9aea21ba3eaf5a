// The "api" and "stream" config sections (schema: server/config/schema/api.json, stream.json) as
// typed values, and what the HTTP server takes from them: its policy (limits, rate limit, CORS,
// allowed hosts), its access rules (MINDER_TOKEN overrides api.token) and its web root.
// Pure apart from reading the environment (the effective token) and the file system (the web
// root); thread-safe.
#pragma once

#include <minder/api/access.hpp>
#include <minder/api/http_server.hpp>

#include <boost/asio/ip/tcp.hpp>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <optional>
#include <string>

namespace minder::server {

struct ApiConfig {
  boost::asio::ip::tcp::endpoint listen{boost::asio::ip::make_address_v4("127.0.0.1"), 8080};
  // Kept hashed ("sha256:" and 64 hex digits, api::hashed_token) whichever form was given.
  std::optional<std::string> token;
  std::optional<std::string> read_token;
  std::optional<std::filesystem::path> web_root;  // nullopt: find_web_root() looks for one
  int io_threads = 1;
  // The limits, rate limit, CORS origins and allowed hosts; its max_frame_fps is the stream
  // section's, which policy_from() sets.
  api::ServerPolicy policy;

  bool operator==(const ApiConfig&) const = default;
};

struct StreamConfig {
  double max_frame_fps = 15.0;
  int jpeg_quality = 75;
  int max_frame_width = 960;

  bool operator==(const StreamConfig&) const = default;
};

// Missing keys take the schema defaults. Throws ConfigError naming the dotted key of a wrong
// type, an out-of-range value or an unknown key, and of what the schema cannot state: a listen
// address that is not IP:PORT ("api.listen"), a malformed hashed token ("api.token"), listening
// beyond loopback without a write token (api.token or MINDER_TOKEN), a read token without a
// write token or equal to it ("api.read_token").
[[nodiscard]] ApiConfig parse_api_config(const nlohmann::json& api);
[[nodiscard]] StreamConfig parse_stream_config(const nlohmann::json& stream);

[[nodiscard]] api::ServerPolicy policy_from(const ApiConfig& api, const StreamConfig& stream);
// MINDER_TOKEN when set (the plain token), else api.token (hashed); nullopt when neither is.
[[nodiscard]] std::optional<std::string> effective_token(const ApiConfig& api);
// The tokens of the config; `network`: the server is bound beyond loopback (the address it is
// bound to, not api.listen, which may have been changed for the next start).
[[nodiscard]] api::AccessRules access_rules(const ApiConfig& api, bool network);
// api.web_root when set; otherwise this checkout's web/ or the installed copy, whichever exists.
[[nodiscard]] std::filesystem::path find_web_root(const std::optional<std::filesystem::path>& configured);

}  // namespace minder::server
