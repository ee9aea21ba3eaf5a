#include <minder/server/people/persons_routes.hpp>

#include <minder/api/router.hpp>
#include <minder/server/people/people_service.hpp>

namespace minder::server {

void add_persons_routes(api::Router& router, std::shared_ptr<const PeopleService> people) {
  router.add_sync(boost::beast::http::verb::get, "/api/v1/persons", api::Access::read,
                  [people](const api::Request&) { return api::Response::json(people->snapshot()); });
}

}  // namespace minder::server
