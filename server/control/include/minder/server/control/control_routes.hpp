// REST routes of the control loop: POST /api/v1/control/{stop,mode,ptz,wheels} (write access)
// and GET /api/v1/control (read access, the last `control` message). Errors are the API's JSON
// errors with the offending field: 400 bad value type, 409 wrong mode, 422 out of range.
#pragma once

#include <functional>
#include <memory>

namespace minder::api {
class Router;
}

namespace minder::server {

class ControlLoop;

// `current` returns the loop of the current device set, or null while there is none (503).
void add_control_routes(api::Router& router, std::function<std::shared_ptr<ControlLoop>()> current);

}  // namespace minder::server
