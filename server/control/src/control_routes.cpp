// /api/v1/control: e-stop, mode, manual PTZ and wheels, and the last control decision.
#include <minder/server/control/control_routes.hpp>

#include <minder/api/router.hpp>
#include <minder/server/control/control_loop.hpp>

namespace minder::server {
namespace {

namespace http = boost::beast::http;
using api::Access;
using api::ApiError;
using api::Request;
using api::Response;
using nlohmann::json;

json object_body(const Request& req) {
  json body = req.json_body();
  if (!body.is_object()) throw ApiError(http::status::bad_request, "bad_json", "the body must be a JSON object");
  return body;
}

std::optional<double> number(const json& body, const char* key) {
  const auto it = body.find(key);
  if (it == body.end() || it->is_null()) return std::nullopt;
  if (!it->is_number()) throw ApiError(http::status::bad_request, "invalid_field", std::string(key) + " must be a number", key);
  return it->get<double>();
}

double required_number(const json& body, const char* key) {
  const auto v = number(body, key);
  if (!v) throw ApiError(http::status::bad_request, "invalid_field", std::string(key) + " is required", key);
  return *v;
}

Response answer(const ControlResult& r, ControlLoop& loop) {
  if (r) throw ApiError(static_cast<http::status>(r->status), r->code, r->message, r->field);
  return Response::json(loop.snapshot());
}

// The control loop of the current device set; 503 while no motors or PTZ head are configured.
std::shared_ptr<ControlLoop> need(const std::function<std::shared_ptr<ControlLoop>()>& current) {
  auto loop = current();
  if (!loop)
    throw ApiError(http::status::service_unavailable, "no_devices",
                   "robot control needs devices.motors or devices.ptz to be configured");
  return loop;
}

}  // namespace

void add_control_routes(api::Router& router, std::function<std::shared_ptr<ControlLoop>()> current) {
  router.add_sync(http::verb::get, "/api/v1/control", Access::read,
                  [current](const Request&) { return Response::json(need(current)->snapshot()); });
  router.add_sync(http::verb::post, "/api/v1/control/stop", Access::write, [current](const Request&) {
    const auto loop = need(current);
    loop->e_stop("e-stop (API)");
    return Response::json(loop->snapshot());
  });
  router.add_sync(http::verb::post, "/api/v1/control/mode", Access::write, [current](const Request& req) {
    const auto held = need(current);
    ControlLoop& loop = *held;
    const json body = object_body(req);
    const auto it = body.find("mode");
    if (it == body.end() || !it->is_string())
      throw ApiError(http::status::bad_request, "invalid_field", "mode must be a string", "mode");
    return answer(loop.set_mode(it->get<std::string>()), loop);
  });
  router.add_sync(http::verb::post, "/api/v1/control/ptz", Access::write, [current](const Request& req) {
    const auto held = need(current);
    ControlLoop& loop = *held;
    const json body = object_body(req);
    ManualPtz cmd{number(body, "pan_speed"), number(body, "tilt_speed"), number(body, "pan_deg"), number(body, "tilt_deg")};
    return answer(loop.manual_ptz(cmd), loop);
  });
  router.add_sync(http::verb::post, "/api/v1/control/wheels", Access::write, [current](const Request& req) {
    const auto held = need(current);
    ControlLoop& loop = *held;
    const json body = object_body(req);
    const double left = required_number(body, "left"), right = required_number(body, "right");
    const double ms = required_number(body, "duration_ms");
    return answer(loop.manual_wheels(left, right, std::chrono::milliseconds(static_cast<long long>(ms))), loop);
  });
}

}  // namespace minder::server
