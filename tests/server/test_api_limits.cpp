// Limits and failure paths on a real server on 127.0.0.1: the per-client rate limit (429 with
// Retry-After), JSON nesting depth, WebSocket message size, image dimensions, oversize bodies, and
// a catalogue of bad requests — malformed JSON, wrong types, missing and unknown fields, corrupt
// images, wrong content types, missing and wrong tokens — each with its status and the one error
// shape, after which the gallery, the objects and the config (in memory and on disk) are unchanged.
#include "support/app_fixture.hpp"
#include "support/http_client.hpp"
#include "support/jpeg_bomb.hpp"

#include <minder/core/source/drawn_face.hpp>

#include <boost/beast/websocket/rfc6455.hpp>
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <fstream>

namespace {

using minder::test::HttpClient;
using minder::test::HttpResult;
using minder::test::RunningApp;
using nlohmann::json;
namespace http = boost::beast::http;

void expect_error(const HttpResult& r, unsigned status, const std::string& code, const std::string& what) {
  EXPECT_EQ(r.status, status) << what << ": " << r.body;
  json body;
  ASSERT_NO_THROW(body = r.json()) << what << ": " << r.body;
  ASSERT_TRUE(body.contains("error") && body["error"].is_object()) << what << ": " << r.body;
  EXPECT_TRUE(body["error"]["message"].is_string()) << what;
  if (!code.empty()) {
    EXPECT_EQ(body["error"]["code"], code) << what << ": " << r.body;
  }
}

std::string encoded(const cv::Mat& img, const char* ext) {
  std::vector<uchar> buf;
  cv::imencode(ext, img, buf);
  return {buf.begin(), buf.end()};
}

// Haar detection everywhere: quick to set up (the default fused detector takes seconds for dlib's HOG).
TEST(ApiLimits, RateLimitAnswers429WithRetryAfter) {
  RunningApp app(json{{"api", {{"rate_limit_per_s", 0.5}, {"rate_limit_burst", 3}}}, {"detector", {{"method", "haar"}}}});
  HttpClient c(app.port());
  for (int i = 0; i < 3; ++i) EXPECT_EQ(c.get("/api/v1/health").status, 200u) << i;
  const auto limited = c.get("/api/v1/health");
  expect_error(limited, 429, "rate_limited", "4th request");
  ASSERT_TRUE(limited.headers.count("Retry-After"));
  const int retry = std::stoi(limited.headers.at("Retry-After"));
  EXPECT_GE(retry, 1);
  EXPECT_LE(retry, 2);  // one token at 0.5 per second
  // WebSocket upgrades count too.
  EXPECT_THROW(minder::test::WsClient ws(app.port()), std::exception);
}

TEST(ApiLimits, JsonDeeperThanTheLimitIsRefusedAndChangesNothing) {
  RunningApp app(json{{"api", {{"max_json_depth", 4}}}, {"detector", {{"method", "haar"}}}});
  HttpClient c(app.port());
  const json before = c.get("/api/v1/config").json();
  // {"stream":{"a":{"b":{"c":{}}}}} nests five objects deep.
  const std::string deep = R"({"stream":{"a":{"b":{"c":{"d":1}}}}})";
  expect_error(c.request(http::verb::patch, "/api/v1/config", deep), 400, "bad_json", "deep patch");
  const std::string very_deep = std::string(100000, '[') + std::string(100000, ']');
  expect_error(c.request(http::verb::post, "/api/v1/people", very_deep), 400, "bad_json", "100000 levels");
  EXPECT_EQ(c.get("/api/v1/config").json(), before);
  EXPECT_TRUE(c.get("/api/v1/people").json()["people"].empty());
  // Within the limit it works.
  EXPECT_EQ(c.request(http::verb::post, "/api/v1/people", json{{"name", "Ada"}}.dump()).status, 201u);
}

TEST(ApiLimits, OversizeWebSocketMessagesCloseTheConnectionWithCode1009) {
  RunningApp app(json{{"api", {{"ws_max_message_bytes", 256}}}, {"detector", {{"method", "haar"}}}});
  minder::test::WsClient ws(app.port());
  EXPECT_EQ(ws.read_type("hello")["type"], "hello");
  ws.send(json{{"subscribe", json::array({"tracks"})}});
  EXPECT_EQ(ws.read_type("subscribed")["topics"], json::array({"tracks"}));
  ws.send_text(R"({"subscribe":["tracks"],"pad":")" + std::string(1000, 'x') + "\"}");
  bool closed = false;
  for (int i = 0; i < 500 && !closed; ++i) {
    try {
      (void)ws.read();
    } catch (const std::exception&) {
      closed = true;
    }
  }
  ASSERT_TRUE(closed);
  EXPECT_EQ(ws.close_code(), boost::beast::websocket::close_code::too_big);
  // Other clients are not affected.
  minder::test::WsClient other(app.port());
  EXPECT_EQ(other.read_type("hello")["type"], "hello");
}

TEST(ApiLimits, BadRequestsGetTheirStatusAndChangeNothing) {
  const std::string token = "write-token-1";
  RunningApp app(json{{"api", {{"token", token}, {"max_body_bytes", 65536}}}, {"detector", {{"method", "haar"}}}});
  HttpClient c(app.port());
  const std::map<std::string, std::string> auth = {{"Authorization", "Bearer " + token}};
  auto send = [&](http::verb m, const std::string& target, const std::string& body,
                  const std::string& type = "application/json", std::map<std::string, std::string> h = {}) {
    if (h.empty()) h = auth;
    return c.request(m, target, body, type, h);
  };
  cv::Mat photo(360, 480, CV_8UC3, cv::Scalar(90, 120, 60));
  minder::core::draw_face(photo, cv::Point(240, 180), 110);
  const auto ada = send(http::verb::post, "/api/v1/people", json{{"name", "Ada"}}.dump());
  ASSERT_EQ(ada.status, 201u) << ada.body;
  const std::string person = "/api/v1/people/" + std::to_string(ada.json()["id"].get<int>());
  ASSERT_EQ(send(http::verb::post, person + "/samples", encoded(photo, ".jpg"), "image/jpeg").status, 201u);
  ASSERT_EQ(send(http::verb::post, "/api/v1/objects", json{{"name", "door"}, {"bearing_deg", 20}}.dump()).status, 201u);

  auto state = [&] {
    return json{{"people", c.get("/api/v1/people").json()},
                {"samples", c.get(person + "/samples").json()},
                {"objects", c.get("/api/v1/objects").json()["objects"]},
                {"master", c.get("/api/v1/master").json()},
                {"config", c.get("/api/v1/config").json()}};
  };
  const json before = state();
  const bool had_overrides = std::filesystem::exists(app.data_dir() / "config.json");

  struct Bad {
    std::string what;
    http::verb method;
    std::string target;
    std::string body;
    std::string type;
    unsigned status;
    std::string code;
    std::map<std::string, std::string> headers = {};
  };
  cv::Mat huge(10, 4100, CV_8UC3, cv::Scalar(0, 0, 0));
  std::string truncated = encoded(photo, ".jpg");
  truncated.resize(truncated.size() / 2);
  const std::vector<Bad> bad = {
      {"malformed JSON", http::verb::post, "/api/v1/people", R"({"name": "Bob")", "application/json", 400, "bad_json"},
      {"JSON that is not an object", http::verb::post, "/api/v1/people", R"(["Bob"])", "application/json", 400, "bad_json"},
      {"wrong type", http::verb::post, "/api/v1/people", R"({"name": 5})", "application/json", 400, "invalid_field"},
      {"missing field", http::verb::post, "/api/v1/people", R"({"role": "known"})", "application/json", 400, "invalid_field"},
      {"unknown field", http::verb::post, "/api/v1/people", R"({"name": "Bob", "age": 3})", "application/json", 400, "invalid_field"},
      {"bad enum", http::verb::patch, person, R"({"role": "boss"})", "application/json", 400, "invalid_field"},
      {"wrong content type", http::verb::post, "/api/v1/people", "name=Bob", "application/x-www-form-urlencoded", 415,
       "unsupported_media_type"},
      {"config: unknown key", http::verb::patch, "/api/v1/config", R"({"stream": {"fps": 3}})", "application/json", 400,
       "invalid_config"},
      {"config: wrong type", http::verb::patch, "/api/v1/config", R"({"stream": {"jpeg_quality": "high"}})",
       "application/json", 400, "invalid_config"},
      {"config: malformed", http::verb::patch, "/api/v1/config", R"({"stream": )", "application/json", 400, "bad_json"},
      {"config: wrong content type", http::verb::patch, "/api/v1/config", "jpeg_quality=5", "text/plain", 415,
       "unsupported_media_type"},
      {"object: wrong type", http::verb::post, "/api/v1/objects", R"({"name": "tv", "box": "left"})", "application/json",
       400, "invalid_field"},
      {"object: unknown field", http::verb::post, "/api/v1/objects", R"({"name": "tv", "colour": "red"})",
       "application/json", 400, "invalid_field"},
      {"master: wrong type", http::verb::put, "/api/v1/master", R"({"person_id": "Ada"})", "application/json", 400,
       "invalid_field"},
      {"corrupt image", http::verb::post, person + "/samples", std::string(4000, '\x42'), "image/jpeg", 422, "not_an_image"},
      {"truncated image", http::verb::post, person + "/samples", truncated, "image/jpeg", 422, ""},
      {"image without a face", http::verb::post, person + "/samples", encoded(cv::Mat(240, 320, CV_8UC3, cv::Scalar(90, 120, 60)), ".png"),
       "image/png", 422, "no_face"},
      {"image too large", http::verb::post, person + "/samples", encoded(huge, ".png"), "image/png", 422, "image_too_large"},
      {"decompression bomb", http::verb::post, person + "/samples", minder::test::jpeg_header_declaring(60000, 50000), "image/jpeg", 422,
       "image_too_large"},
      {"image as JSON", http::verb::post, person + "/samples", "{}", "application/json", 415, "unsupported_media_type"},
      {"empty image", http::verb::post, person + "/samples", "", "image/jpeg", 400, ""},
      {"oversize body", http::verb::post, person + "/samples", std::string(70000, '\xff'), "image/jpeg", 413,
       "payload_too_large"},
      {"oversize JSON", http::verb::post, "/api/v1/people", json{{"name", std::string(70000, 'a')}}.dump(), "application/json",
       413, "payload_too_large"},
      {"no token", http::verb::post, "/api/v1/people", R"({"name": "Bob"})", "application/json", 401, "unauthorized",
       {{"Accept", "application/json"}}},
      {"wrong token", http::verb::post, "/api/v1/people", R"({"name": "Bob"})", "application/json", 403, "forbidden",
       {{"Authorization", "Bearer not-the-token"}}},
      {"no token on config", http::verb::patch, "/api/v1/config", R"({"stream": {"jpeg_quality": 50}})", "application/json",
       401, "unauthorized", {{"Accept", "application/json"}}},
      {"wrong token on a sample", http::verb::post, person + "/samples", encoded(photo, ".jpg"), "image/jpeg", 403,
       "forbidden", {{"Authorization", "Bearer not-the-token"}}},
      {"wrong token on delete", http::verb::delete_, person, "", "", 403, "forbidden", {{"Authorization", "Bearer nope-nope"}}},
  };
  for (const auto& b : bad) expect_error(send(b.method, b.target, b.body, b.type, b.headers), b.status, b.code, b.what);

  EXPECT_EQ(state(), before);
  EXPECT_EQ(std::filesystem::exists(app.data_dir() / "config.json"), had_overrides);
}

}  // namespace
