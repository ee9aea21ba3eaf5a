// /api/v1/devices and /api/v1/devices/{name}: each link's state and counters, and the details
// of one device (PTZ position and zoom, laser scan summary and target distance, wheel commands,
// sonar sectors).
#include "routes.hpp"

#include <minder/server/device_config.hpp>

namespace minder::server {

void add_device_routes(api::Router& router, std::function<std::shared_ptr<hw::Devices>()> devices) {
  router.add_sync(http::verb::get, "/api/v1/devices", Access::read, [devices](const Request&) {
    const auto d = devices();
    return Response::json(d ? devices_to_json(*d) : nlohmann::json{{"devices", nlohmann::json::array()}});
  });
  router.add_sync(http::verb::get, "/api/v1/devices/{name}", Access::read, [devices](const Request& req) {
    const auto d = devices();
    const std::string& name = req.params.at("name");
    auto j = d ? device_to_json(*d, name) : std::nullopt;
    if (!j) throw ApiError(http::status::not_found, "not_found", "no device '" + name + "' is configured");
    return Response::json(*j);
  });
}

}  // namespace minder::server
