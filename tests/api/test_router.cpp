// The Router on its own: which handler a request reaches, and the error every other request gets.
#include <minder/api/router.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <memory>
#include <optional>
#include <stdexcept>

namespace minder::api {
namespace {

using nlohmann::json;

std::unique_ptr<Router> make_people_router() {
  auto router = std::make_unique<Router>();
  Router& r = *router;
  r.add_sync(http::verb::get, "/api/v1/people/{id}/samples/{sid}", Access::open, [](const Request& q) {
    return Response::json({{"id", q.params.at("id")}, {"sid", q.params.at("sid")}});
  });
  r.add_sync(http::verb::get, "/api/v1/people", Access::read, [](const Request&) { return Response::json({{"list", true}}); });
  r.add_sync(http::verb::post, "/api/v1/people", Access::write,
             [](const Request& q) { return Response::json(q.json_body(), http::status::created); });
  r.accept_bodies(http::verb::post, "/api/v1/people", {"application/json"});
  r.add_sync(http::verb::get, "/api/v1/boom", Access::open, [](const Request&) -> Response {
    throw std::runtime_error("kaput");
  });
  r.add_sync(http::verb::get, "/api/v1/gone", Access::open, [](const Request&) -> Response {
    throw ApiError(http::status::conflict, "conflict", "no");
  });
  r.set_fallback([](Request, Reply reply) {
    Response res;
    res.content_type = "text/html";
    res.body = "static";
    reply(std::move(res));
  });
  r.set_access(AccessRules("w", "r"));
  return router;
}

// Built once; dispatch() is const.
const Router& people_router() {
  static const std::unique_ptr<Router> router = make_people_router();
  return *router;
}

Response dispatch(const Router& router, http::verb method, std::string path, std::optional<std::string> token = {},
                  std::string body = {}, std::string content_type = {}) {
  Request q;
  q.method = method;
  q.path = std::move(path);
  q.caller = router.identify(token);
  q.body = std::move(body);
  q.content_type = std::move(content_type);
  std::optional<Response> out;
  router.dispatch(std::move(q), [&](Response r) { out = std::move(r); });
  EXPECT_TRUE(out) << "the reply was not called";
  return out.value_or(Response{});
}

std::string code(const Response& r) { return json::parse(r.body)["error"]["code"]; }

TEST(Router, MatchesPatternsAndFillsTheirParameters) {
  const Router& router = people_router();
  const Response r = dispatch(router, http::verb::get, "/api/v1/people/7/samples/x9");
  EXPECT_EQ(r.status, http::status::ok);
  EXPECT_EQ(json::parse(r.body), json({{"id", "7"}, {"sid", "x9"}}));
  EXPECT_EQ(dispatch(router, http::verb::head, "/api/v1/people/7/samples/x9").status, http::status::ok);
  EXPECT_EQ(router.route_label(http::verb::get, "/api/v1/people/7/samples/x9"), "/api/v1/people/{id}/samples/{sid}");
  EXPECT_EQ(router.route_label(http::verb::get, "/api/v1/people/7"), "other");
}

TEST(Router, UnknownPathsAre404AndWrongMethods405WithAllow) {
  const Router& router = people_router();
  const Response missing = dispatch(router, http::verb::get, "/api/v1/people/7");
  EXPECT_EQ(missing.status, http::status::not_found);
  EXPECT_EQ(code(missing), "not_found");
  const Response wrong = dispatch(router, http::verb::delete_, "/api/v1/people", "w");
  EXPECT_EQ(wrong.status, http::status::method_not_allowed);
  ASSERT_EQ(wrong.headers.size(), 1u);
  EXPECT_EQ(wrong.headers[0], (std::pair<std::string, std::string>{"Allow", "GET, POST"}));
}

TEST(Router, TheFallbackServesOnlyGetsOutsideTheApi) {
  const Router& router = people_router();
  EXPECT_EQ(dispatch(router, http::verb::get, "/index.html").body, "static");
  EXPECT_EQ(dispatch(router, http::verb::get, "/api/v1/nothing").status, http::status::not_found);
  EXPECT_EQ(dispatch(router, http::verb::post, "/index.html").status, http::status::not_found);
}

TEST(Router, AccessIs401WithoutATokenAnd403WithTooWeakAOne) {
  const Router& router = people_router();
  EXPECT_EQ(dispatch(router, http::verb::get, "/api/v1/people").status, http::status::unauthorized);
  EXPECT_EQ(dispatch(router, http::verb::get, "/api/v1/people", "r").status, http::status::ok);
  EXPECT_EQ(dispatch(router, http::verb::get, "/api/v1/people", "w").status, http::status::ok);
  const Response read_writes = dispatch(router, http::verb::post, "/api/v1/people", "r", "{}", "application/json");
  EXPECT_EQ(read_writes.status, http::status::forbidden);
  EXPECT_EQ(code(read_writes), "forbidden");
  EXPECT_EQ(dispatch(router, http::verb::post, "/api/v1/people", "nope", "{}", "application/json").status,
            http::status::forbidden);
}

TEST(Router, ABodyOnlyInAMediaTypeTheRouteTakes) {
  const Router& router = people_router();
  EXPECT_EQ(dispatch(router, http::verb::post, "/api/v1/people", "w", "a=b", "text/plain").status,
            http::status::unsupported_media_type);
  EXPECT_EQ(dispatch(router, http::verb::get, "/api/v1/people", "w", "{}", "application/json").status,
            http::status::unsupported_media_type);
  const Response made = dispatch(router, http::verb::post, "/api/v1/people", "w", R"({"name":"ann"})", "application/json");
  EXPECT_EQ(made.status, http::status::created);
  EXPECT_EQ(json::parse(made.body)["name"], "ann");
  EXPECT_EQ(code(dispatch(router, http::verb::post, "/api/v1/people", "w", "{", "application/json")), "bad_json");
  EXPECT_THROW(make_people_router()->accept_bodies(http::verb::put, "/api/v1/people", {}), std::invalid_argument);
}

TEST(Router, HandlerExceptionsBecomeErrorResponses) {
  const Router& router = people_router();
  const Response conflict = dispatch(router, http::verb::get, "/api/v1/gone");
  EXPECT_EQ(conflict.status, http::status::conflict);
  EXPECT_EQ(code(conflict), "conflict");
  const Response boom = dispatch(router, http::verb::get, "/api/v1/boom");
  EXPECT_EQ(boom.status, http::status::internal_server_error);
  EXPECT_EQ(code(boom), "internal");
}

}  // namespace
}  // namespace minder::api
