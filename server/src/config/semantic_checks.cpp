#include <minder/server/config/semantic_checks.hpp>
#include <minder/server/config_error.hpp>

#include <minder/api/http_server.hpp>
#include <minder/core/source/frame_source.hpp>

#include <cstdlib>

namespace minder::server {

void check_semantics(const nlohmann::json& config) {
  try {
    (void)core::parse_source_spec(config["source"]["spec"].get<std::string>());
  } catch (const std::invalid_argument& e) {
    throw ConfigError("source.spec", e.what());
  }
  boost::asio::ip::tcp::endpoint ep;
  try {
    ep = api::parse_endpoint(config["api"]["listen"].get<std::string>());
  } catch (const std::invalid_argument& e) {
    throw ConfigError("api.listen", e.what());
  }
  const char* env_token = std::getenv("MINDER_TOKEN");
  const bool has_token = (env_token && *env_token) || !config["api"]["token"].is_null();
  // Beyond loopback anyone on the network could drive the motors: refuse without a token.
  if (!api::is_loopback(ep.address()) && !has_token)
    throw ConfigError("api.listen", "listening on " + ep.address().to_string() +
                                        " (not loopback) needs api.token or MINDER_TOKEN to be set");
}

}  // namespace minder::server
