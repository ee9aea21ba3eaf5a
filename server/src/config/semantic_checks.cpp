#include <minder/server/config/semantic_checks.hpp>
#include <minder/server/config_error.hpp>

#include <minder/server/config/attention_config.hpp>
#include <minder/server/config/detector_config.hpp>
#include <minder/server/config/mqtt_config.hpp>
#include <minder/server/config/recognition_config.hpp>
#include <minder/server/config/tracker_config.hpp>
#include <minder/server/device_config.hpp>
#include <minder/server/sim/sim_config.hpp>
#include <minder/server/sim/sim_rig.hpp>

#include <minder/api/http_server.hpp>
#include <minder/core/source/frame_source.hpp>

#include <cstdlib>

namespace minder::server {

void check_semantics(const nlohmann::json& config) {
  // Each section's own parser knows the rules the schema cannot state (a camera given by half,
  // two wheels on one channel); running them here makes a PATCH fail with the key instead of
  // being accepted and then ignored.
  (void)detector_params_from_json(config["detector"]);
  (void)parse_tracker_config(config["tracker"]);
  (void)parse_recognition_config(config["recognition"]);
  (void)attention_config_from_json(config["attention"]);
  (void)devices_config_from_json(config["devices"]);
  (void)sim::parse_sim_config(config["sim"]);
  (void)parse_mqtt_config(config["mqtt"]);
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
  const char* env_token = std::getenv("MINDER_TOKEN");
  const bool has_token = (env_token && *env_token) || !config["api"]["token"].is_null();
  // Beyond loopback anyone on the network could drive the motors: refuse without a token.
  if (!api::is_loopback(ep.address()) && !has_token)
    throw ConfigError("api.listen", "listening on " + ep.address().to_string() +
                                        " (not loopback) needs api.token or MINDER_TOKEN to be set");
}

}  // namespace minder::server
