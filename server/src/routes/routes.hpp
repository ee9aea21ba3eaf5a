// Internal: the REST routes, grouped by resource, each group added by one function. They see
// the application only through AppServices, so a route file needs no knowledge of the wiring.
#pragma once

#include <minder/api/router.hpp>
#include <minder/server/config/config_store.hpp>

#include <boost/asio/any_io_executor.hpp>
#include <nlohmann/json.hpp>

#include <functional>

namespace minder::server {

struct AppServices {
  ConfigStore& config;
  // Work that must not run on an I/O thread (file writes, restarts) is posted here.
  boost::asio::any_io_executor control;
  std::function<nlohmann::json()> health;
  std::function<nlohmann::json()> status;
  std::function<nlohmann::json()> tracks;  // the newest tracks message
};

// /api/v1/health, /api/v1/status, /api/v1/config (+ /schema), /api/v1/tracks.
void add_system_routes(api::Router& router, const AppServices& services);

// The config as clients see it: secrets replaced by "***".
[[nodiscard]] nlohmann::json redacted_config(nlohmann::json config);

}  // namespace minder::server
