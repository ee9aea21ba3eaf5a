#include <minder/server/config/semantic_checks.hpp>
#include <minder/server/config_error.hpp>

#include <minder/server/sim/sim_rig.hpp>

#include <minder/api/access.hpp>
#include <minder/api/http_server.hpp>
#include <minder/server/api_settings.hpp>
#include <minder/core/source/frame_source.hpp>

namespace minder::server {

void check_semantics(const nlohmann::json& config) {
  try {
    if (const auto spec = config["source"]["spec"].get<std::string>(); !sim::is_sim_source(spec))
      (void)core::parse_source_spec(spec);
  } catch (const std::invalid_argument& e) {
    throw ConfigError("source.spec", e.what());
  }
  boost::asio::ip::tcp::endpoint ep;
  try {
    ep = api::parse_endpoint(config["api"]["listen"].get<std::string>());
  } catch (const std::invalid_argument& e) {
    throw ConfigError("api.listen", e.what());
  }
  for (const char* key : {"token", "read_token"})
    if (const auto& t = config["api"][key]; t.is_string() && api::malformed_hashed_token(t.get<std::string>()))
      throw ConfigError(std::string("api.") + key, "a hashed token is \"sha256:\" and 64 lower-case hex digits");
  const auto write_token = effective_token(config);  // MINDER_TOKEN or api.token
  // Beyond loopback anyone on the network could watch the camera and drive the motors.
  if (!api::is_loopback(ep.address()) && !write_token)
    throw ConfigError("api.listen", "listening on " + ep.address().to_string() +
                                        " (not loopback) needs api.token or MINDER_TOKEN to be set");
  if (const auto& read = config["api"]["read_token"]; !read.is_null()) {
    // A viewer token alone would leave nobody able to change anything.
    if (!write_token)
      throw ConfigError("api.read_token", "a read token needs api.token or MINDER_TOKEN (the write token) as well");
    if (api::configured_digest(read.get<std::string>()) == api::configured_digest(*write_token))
      throw ConfigError("api.read_token", "must differ from the write token (api.token or MINDER_TOKEN)");
  }
}

}  // namespace minder::server
