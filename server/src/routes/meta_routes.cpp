// The API's description of itself: the OpenAPI document and the Prometheus metrics.
#include "routes.hpp"

#include <minder/server/metrics.hpp>
#include <minder/server/openapi.hpp>

namespace minder::server {

void add_meta_routes(api::Router& router, std::function<std::string()> metrics_text) {
  router.add_sync(http::verb::get, "/api/v1/openapi.json", Access::read,
                  [](const Request&) { return Response::json(openapi_document()); });
  router.add_sync(http::verb::get, "/metrics", Access::read, [metrics_text = std::move(metrics_text)](const Request&) {
    Response r;
    r.body = metrics_text();
    r.content_type = ServerMetrics::kContentType;
    return r;
  });
}

}  // namespace minder::server
