// REST route of the laser people: GET /api/v1/persons (read access), the latest `persons`
// message. Following a person is PUT /api/v1/master with `laser_track_id` (the people routes).
#pragma once

#include <memory>

namespace minder::api {
class Router;
}

namespace minder::server {

class PeopleService;

void add_persons_routes(api::Router& router, std::shared_ptr<const PeopleService> people);

}  // namespace minder::server
