// REST routes of the control loop: POST /api/v1/control/{stop,mode,ptz,wheels} (write access)
// and GET /api/v1/control (read access, the last `control` message). Errors are the API's JSON
// errors with the offending field: 400 bad value type, 409 wrong mode, 422 out of range.
#pragma once

namespace minder::api {
class Router;
}

namespace minder::server {

class ControlLoop;

// `loop` must outlive the router's use.
void add_control_routes(api::Router& router, ControlLoop& loop);

}  // namespace minder::server
