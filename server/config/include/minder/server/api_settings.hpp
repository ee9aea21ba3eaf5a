// The HTTP server's settings from the effective config's `api` and `stream` sections: the
// server policy (limits, rate limit, CORS, allowed hosts), the access rules (MINDER_TOKEN
// overrides api.token) and the web root. The config is already validated against the schema, so these only read it.
// Pure apart from reading the environment and the file system; thread-safe.
#pragma once

#include <minder/api/http_server.hpp>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <optional>
#include <string>

namespace minder::server {

[[nodiscard]] api::ServerPolicy policy_from(const nlohmann::json& config);
[[nodiscard]] std::optional<std::string> effective_token(const nlohmann::json& config);
// The tokens of the config; `network`: the server is bound beyond loopback (the address it is
// bound to, not api.listen, which may have been changed for the next start).
[[nodiscard]] api::AccessRules access_rules(const nlohmann::json& config, bool network);
// api.web_root when set; otherwise this checkout's web/ or the installed copy, whichever exists.
[[nodiscard]] std::filesystem::path find_web_root(const nlohmann::json& configured);

}  // namespace minder::server
