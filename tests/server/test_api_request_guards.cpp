// The checks every request passes before any route sees it, on a real server on 127.0.0.1: a
// Host that does not name the server gets 421 (DNS rebinding), a page of a foreign Origin 403
// (cross-site requests), and a body in a media type the operation does not take 415 — plain
// requests and WebSocket upgrades alike, and none of them changes anything.
#include "support/app_fixture.hpp"
#include "support/http_client.hpp"

#include <gtest/gtest.h>

namespace {

namespace http = boost::beast::http;
using minder::test::HttpClient;
using minder::test::HttpResult;
using minder::test::RunningApp;
using nlohmann::json;

const auto& kUpgrade = minder::test::kUpgradeHeaders;

void expect_error(const HttpResult& r, unsigned status, const std::string& code, const std::string& what) {
  EXPECT_EQ(r.status, status) << what << ": " << r.body;
  json body;
  ASSERT_NO_THROW(body = r.json()) << what << ": " << r.body;
  EXPECT_EQ(body["error"]["code"], code) << what << ": " << r.body;
  EXPECT_TRUE(body["error"]["message"].is_string()) << what;
}

std::map<std::string, std::string> with(std::map<std::string, std::string> h, const std::string& k, const std::string& v) {
  h[k] = v;
  return h;
}

std::size_t people(HttpClient& c) { return c.get("/api/v1/people").json()["people"].size(); }

TEST(ApiRequestGuards, AForeignHostGets421OnReadsChangesAndUpgrades) {
  RunningApp app(json{{"detector", {{"method", "haar"}}}});
  HttpClient c(app.port());
  const std::map<std::string, std::string> evil = {{"Host", "evil.example"}};
  expect_error(c.get("/api/v1/people", evil), 421, "misdirected_request", "GET");
  expect_error(c.request(http::verb::post, "/api/v1/people", json{{"name", "Eve"}}.dump(), "application/json", evil), 421,
               "misdirected_request", "POST");
  expect_error(c.request(http::verb::get, "/api/v1/stream", "", "", with(kUpgrade, "Host", "evil.example:" + std::to_string(app.port()))),
               421, "misdirected_request", "upgrade");
  expect_error(c.get("/", evil), 421, "misdirected_request", "the dashboard");
  expect_error(c.get("/api/v1/health", {{"Host", ""}}), 421, "misdirected_request", "an empty Host");
  EXPECT_EQ(people(c), 0u) << "nobody was created";
}

TEST(ApiRequestGuards, LoopbackNamesAndAllowedHostsAreServed) {
  RunningApp app(json{{"api", {{"allowed_hosts", {"robot.local"}}}}, {"detector", {{"method", "haar"}}}});
  HttpClient c(app.port());
  const std::string port = ":" + std::to_string(app.port());
  for (const std::string& host : std::vector<std::string>{"localhost" + port, "127.0.0.1" + port, "[::1]" + port, "127.0.0.1",
                                                          "localhost", "robot.local" + port, "Robot.Local"}) {
    EXPECT_EQ(c.get("/api/v1/people", {{"Host", host}}).status, 200u) << host;
    EXPECT_EQ(c.request(http::verb::get, "/api/v1/stream", "", "", with(kUpgrade, "Host", host)).status, 101u) << host;
  }
  EXPECT_EQ(c.request(http::verb::post, "/api/v1/people", json{{"name", "Ada"}}.dump(), "application/json",
                      {{"Host", "robot.local" + port}})
                .status,
            201u);
  // The list is read at once after a PATCH.
  ASSERT_EQ(c.patch_json("/api/v1/config", {{"api", {{"allowed_hosts", json::array()}}}}).status, 200u);
  expect_error(c.get("/api/v1/people", {{"Host", "robot.local" + port}}), 421, "misdirected_request", "after the PATCH");
}

TEST(ApiRequestGuards, PagesOfForeignOriginsAreRefused) {
  RunningApp app(json{{"api", {{"cors_origins", {"https://app.example.org"}}}}, {"detector", {{"method", "haar"}}}});
  HttpClient c(app.port());
  const std::string self = "http://127.0.0.1:" + std::to_string(app.port());
  expect_error(c.get("/api/v1/people", {{"Origin", "http://evil.example"}}), 403, "forbidden_origin", "GET");
  expect_error(c.request(http::verb::post, "/api/v1/people/1/samples", "--x\r\n", "multipart/form-data; boundary=x",
                         {{"Origin", "http://evil.example"}}),
               403, "forbidden_origin", "a cross-site form");
  expect_error(c.request(http::verb::get, "/api/v1/stream", "", "", with(kUpgrade, "Origin", "http://evil.example")), 403,
               "forbidden_origin", "a cross-site WebSocket");
  expect_error(c.get("/api/v1/people", {{"Origin", "null"}}), 403, "forbidden_origin", "a sandboxed page");
  EXPECT_EQ(c.get("/api/v1/people", {{"Origin", self}}).status, 200u);
  EXPECT_EQ(c.request(http::verb::post, "/api/v1/people", json{{"name", "Ada"}}.dump(), "application/json", {{"Origin", self}}).status,
            201u);
  EXPECT_EQ(c.request(http::verb::get, "/api/v1/stream", "", "", with(kUpgrade, "Origin", self)).status, 101u);
  EXPECT_EQ(c.get("/api/v1/people", {{"Origin", "https://app.example.org"}}).status, 200u);
  EXPECT_EQ(people(c), 1u);
}

TEST(ApiRequestGuards, BodiesInMediaTypesTheOperationDoesNotTakeGet415) {
  RunningApp app(json{{"detector", {{"method", "haar"}}}});
  HttpClient c(app.port());
  const std::string ada = json{{"name", "Ada"}}.dump();
  expect_error(c.request(http::verb::post, "/api/v1/people", ada, "text/plain"), 415, "unsupported_media_type", "text/plain");
  expect_error(c.request(http::verb::post, "/api/v1/people", "--x\r\nname=Ada\r\n--x--\r\n", "multipart/form-data; boundary=x"),
               415, "unsupported_media_type", "a form to a JSON operation");
  expect_error(c.request(http::verb::post, "/api/v1/people", ada, "application/merge-patch+json"), 415,
               "unsupported_media_type", "merge-patch where only PATCH /config takes it");
  expect_error(c.request(http::verb::post, "/api/v1/people", ada, ""), 415, "unsupported_media_type", "no Content-Type");
  EXPECT_EQ(people(c), 0u);
  EXPECT_EQ(c.request(http::verb::post, "/api/v1/people", ada, "application/json; charset=utf-8").status, 201u);
  const std::string id = std::to_string(c.get("/api/v1/people").json()["people"][0]["id"].get<int>());

  // Operations without a request body take none.
  expect_error(c.request(http::verb::delete_, "/api/v1/people/" + id, "{}", "application/json"), 415, "unsupported_media_type",
               "DELETE with a body");
  expect_error(c.request(http::verb::get, "/api/v1/people", "{}", "application/json"), 415, "unsupported_media_type",
               "GET with a body");
  expect_error(c.request(http::verb::post, "/api/v1/control/stop", "stop", "text/plain"), 415, "unsupported_media_type",
               "POST control/stop with a text body");
  // The stop takes the empty JSON object clients send out of habit: a stop is never refused for it.
  EXPECT_NE(c.request(http::verb::post, "/api/v1/control/stop", "{}", "application/json").status, 415u);
  EXPECT_EQ(people(c), 1u);

  // Each operation's own types: merge-patch for the config, images for samples.
  EXPECT_EQ(c.request(http::verb::patch, "/api/v1/config", json{{"stream", {{"jpeg_quality", 71}}}}.dump(),
                      "application/merge-patch+json")
                .status,
            200u);
  expect_error(c.request(http::verb::patch, "/api/v1/config", "jpeg_quality=72", "application/x-www-form-urlencoded"), 415,
               "unsupported_media_type", "a form PATCH");
  EXPECT_EQ(c.get("/api/v1/config").json()["stream"]["jpeg_quality"], 71);
  expect_error(c.request(http::verb::post, "/api/v1/people/" + id + "/samples", "GIF89a", "image/gif"), 415,
               "unsupported_media_type", "a GIF");
  EXPECT_EQ(c.request(http::verb::post, "/api/v1/people/" + id + "/samples", std::string(300, 'x'), "image/png").status, 422u)
      << "a PNG-typed body reaches the upload, which finds it is no image";
}

}  // namespace
