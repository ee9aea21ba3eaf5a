// HTTP: raw request bytes through Beast's parser (with the server's kind of limits), the
// conversion to the Router's request (percent-decoded path and query, media type, bearer), the
// Host check and the Router itself, over a route table shaped like the server's (path
// parameters, access levels, JSON, merge-patch and multipart bodies, a static-file fallback).
// Every request is answered exactly once with a status the API documents (never a 500: that is
// an exception nobody expected).
#include "fuzz_support.hpp"

#include "request_from_http.hpp"

#include <minder/api/host_check.hpp>
#include <minder/api/multipart.hpp>
#include <minder/api/router.hpp>

#include <boost/asio/buffer.hpp>
#include <boost/asio/ip/address.hpp>
#include <boost/beast/http/parser.hpp>
#include <boost/beast/http/string_body.hpp>

using namespace minder::api;
using minder::fuzz::require;
namespace beast = boost::beast;

namespace {

constexpr std::string_view kWriteToken = "write-token-0123456789";
constexpr std::string_view kReadToken = "read-token-0123456789";

Response ok(const Request& r) {
  return Response::json({{"path", r.path}, {"params", r.params}, {"query", r.query}});
}

void add_routes(Router& router) {
  router.add_sync(http::verb::get, "/api/v1/health", Access::open, ok);
  router.add_sync(http::verb::get, "/api/v1/people", Access::read, ok);
  router.add_sync(http::verb::post, "/api/v1/people", Access::write,
                  [](const Request& r) { return Response::json(r.json_body(), http::status::created); });
  router.accept_bodies(http::verb::post, "/api/v1/people", {"application/json"});
  router.add_sync(http::verb::get, "/api/v1/people/{id}", Access::read, ok);
  router.add_sync(http::verb::delete_, "/api/v1/people/{id}", Access::write, ok);
  router.add_sync(http::verb::get, "/api/v1/people/{id}/samples/{sid}/image", Access::read, ok);
  router.add_sync(http::verb::post, "/api/v1/people/{id}/samples", Access::write, [](const Request& r) {
    const auto parts = parse_multipart(r.body, multipart_boundary(r.content_type_full), {4, 1u << 16, 1u << 10});
    return Response::json({{"parts", parts.size()}}, http::status::created);
  });
  router.accept_bodies(http::verb::post, "/api/v1/people/{id}/samples", {"multipart/form-data"});
  router.add_sync(http::verb::patch, "/api/v1/config", Access::write, [](const Request& r) {
    auto patch = r.json_body();
    if (!patch.is_object()) throw ApiError(http::status::bad_request, "invalid_config", "not an object");
    return Response::json(patch);
  });
  router.accept_bodies(http::verb::patch, "/api/v1/config", {"application/merge-patch+json", "application/json"});
  // A handler that answers later, from elsewhere, as the heavy routes do.
  router.add(http::verb::put, "/api/v1/people/{id}", Access::write,
             [](Request r, Reply reply) { reply(Response::json({{"id", r.params.at("id")}})); });
  router.accept_bodies(http::verb::put, "/api/v1/people/{id}", {"application/json"});
  router.set_fallback([](Request r, Reply reply) {
    Response res;
    res.content_type = "text/plain";
    res.body = r.path;
    reply(std::move(res));
  });
  // Beyond loopback: reads need the read token, changes the write token.
  router.set_access(AccessRules(kWriteToken, kReadToken, true));
}

bool documented(http::status s) {
  switch (s) {
    case http::status::ok: case http::status::created: case http::status::bad_request:
    case http::status::unauthorized: case http::status::forbidden: case http::status::not_found:
    case http::status::method_not_allowed: case http::status::payload_too_large:
    case http::status::unsupported_media_type: return true;
    default: return false;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static Router& router = *[] {
    auto* r = new Router;  // lives as long as the process, as the server's does
    add_routes(*r);
    return r;
  }();

  beast::http::request_parser<beast::http::string_body> parser;
  parser.eager(true);
  parser.header_limit(8 * 1024);
  parser.body_limit(64 * 1024);
  beast::error_code ec;
  boost::asio::const_buffer rest(data, size);
  while (rest.size() > 0 && !parser.is_done()) {
    const std::size_t used = parser.put(rest, ec);
    if (ec == beast::http::error::need_more) break;
    if (ec) return 0;  // the session answers 400, 413 or 431 and closes
    if (used == 0) break;
    rest += used;
  }
  if (!parser.is_done()) {
    if (!parser.got_some()) return 0;  // nothing arrived: the session just waits
    parser.put_eof(ec);
    if (ec || !parser.is_done()) return 0;
  }
  const auto& message = parser.get();
  (void)host_allowed(message[beast::http::field::host], boost::asio::ip::make_address("127.0.0.1"), {"robot.local"});
  if (const auto origin = message.find(beast::http::field::origin); origin != message.end())
    (void)origin_allowed(origin->value(), boost::asio::ip::make_address("127.0.0.1"), {"robot.local"},
                         {"http://dashboard.example"});

  auto request = to_request(message, "127.0.0.1");
  if (!request) return 0;  // 400 malformed request target
  require(!request->path.empty() && request->path.front() == '/', "a routed path starts with '/'");
  request->max_json_depth = 8;
  request->caller = router.identify(request->bearer);
  (void)router.route_label(request->method, request->path);

  int replies = 0;
  router.dispatch(std::move(*request), [&](Response r) {
    ++replies;
    require(documented(r.status), "the status is one the API documents");
  });
  require(replies == 1, "every request is answered exactly once");
  return 0;
}
