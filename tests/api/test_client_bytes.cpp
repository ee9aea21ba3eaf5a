// Answers built from the client's own bytes: a percent-decoded path need not be UTF-8, and the
// JSON a reply carries must still be valid JSON; a body that is not JSON the API takes is a 400.
#include <minder/api/router.hpp>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <optional>

namespace ma = minder::api;
using boost::beast::http::status;
using boost::beast::http::verb;

namespace {

ma::Response dispatch(const ma::Router& router, verb method, const std::string& path) {
  ma::Request request;
  request.method = method;
  request.path = path;
  std::optional<ma::Response> answer;
  router.dispatch(std::move(request), [&](ma::Response r) { answer = std::move(r); });
  EXPECT_TRUE(answer.has_value()) << "no reply to " << path;
  return answer.value_or(ma::Response{});
}

void add_person_route(ma::Router& router) {
  router.add_sync(verb::get, "/api/v1/people/{id}", ma::Access::open, [](const ma::Request& r) {
    return ma::Response::json({{"id", r.params.at("id")}});
  });
}

}  // namespace

TEST(Router, AnswersAnUnknownPathThatIsNotUtf8WithJson) {
  ma::Router router;
  add_person_route(router);
  const auto r = dispatch(router, verb::get, "/api/v1/\xff\xfe");  // what "%FF%FE" decodes to
  EXPECT_EQ(r.status, status::not_found);
  const auto body = nlohmann::json::parse(r.body);
  EXPECT_EQ(body["error"]["code"], "not_found");
}

TEST(Router, AnswersAWrongMethodOnAPathThatIsNotUtf8WithJson) {
  ma::Router router;
  add_person_route(router);
  const auto r = dispatch(router, verb::post, "/api/v1/people/\xc3");
  EXPECT_EQ(r.status, status::method_not_allowed);
  EXPECT_EQ(nlohmann::json::parse(r.body)["error"]["code"], "method_not_allowed");
}

TEST(Router, EchoesAPathParameterThatIsNotUtf8AsValidJson) {
  ma::Router router;
  add_person_route(router);
  const auto r = dispatch(router, verb::get, "/api/v1/people/a\xff");
  EXPECT_EQ(r.status, status::ok);
  EXPECT_EQ(nlohmann::json::parse(r.body)["id"], "a\xef\xbf\xbd");  // U+FFFD for the stray byte
}

// nlohmann::json reports a number beyond a double's range as out_of_range, not as a parse error:
// still a body that is not JSON the API can take (400), not an internal error (500).
TEST(Request, ANumberBeyondADoubleIsBadJson) {
  ma::Request request;
  request.content_type = "application/json";
  request.body = R"({"fps": 1e309})";
  try {
    (void)request.json_body();
    ADD_FAILURE() << "the body was accepted";
  } catch (const ma::ApiError& e) {
    EXPECT_EQ(e.status, status::bad_request);
    EXPECT_EQ(e.code, "bad_json");
  }
}
