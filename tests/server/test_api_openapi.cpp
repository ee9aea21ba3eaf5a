// The OpenAPI document kept true: (a) every Router route is documented with its access level and
// nothing else is, (b) every documented operation is called on a real server on 127.0.0.1 and
// answers with statuses the document lists, success and failure, with bodies of the documented
// shape (type and required keys) and errors in the one error shape.
#include "support/api_probe.hpp"
#include "support/app_fixture.hpp"
#include "support/http_client.hpp"

#include <minder/core/source/drawn_face.hpp>
#include <minder/server/gallery/gallery.hpp>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <functional>
#include <map>
#include <regex>
#include <thread>

namespace {

using minder::test::HttpClient;
using minder::test::HttpResult;
using minder::test::RunningApp;
using nlohmann::json;
namespace http = boost::beast::http;

const std::string kWrite = "write-token-1";
const std::string kRead = "read-token-1";

std::string access_name(minder::api::Access a) {
  switch (a) {
    case minder::api::Access::open: return "open";
    case minder::api::Access::read: return "read";
    case minder::api::Access::write: return "write";
  }
  return "?";
}

// Haar detection throughout: the default fused detector takes seconds to set up (dlib's HOG),
// which these tests do not need.
TEST(OpenApi, DocumentsEveryRouteWithItsAccessAndNothingElse) {
  RunningApp app(json{{"detector", {{"method", "haar"}}}});
  HttpClient c(app.port());
  const auto r = c.get("/api/v1/openapi.json");
  ASSERT_EQ(r.status, 200u);
  const json doc = r.json();
  EXPECT_EQ(doc["openapi"].get<std::string>().substr(0, 2), "3.");
  EXPECT_EQ(doc["info"]["version"], MINDER_VERSION);
  EXPECT_EQ(doc, minder::server::openapi_document());

  std::set<std::string> routed;
  for (const auto& route : app.app().routes()) {
    const std::string key = std::string(http::to_string(route.method)) + " " + route.pattern;
    routed.insert(key);
    const auto documented = minder::test::documented_operations(doc, false);
    if (!documented.count(key)) {
      ADD_FAILURE() << "route not documented: " << key;
      continue;
    }
    EXPECT_EQ(minder::test::operation(doc, key).value("x-access", ""), access_name(route.access)) << key;
  }
  for (const auto& key : minder::test::documented_operations(doc, false))
    EXPECT_TRUE(routed.count(key)) << "documented but not routed: " << key;

  // Every reference resolves, and every error response uses the one error shape.
  std::function<void(const json&)> walk = [&](const json& node) {
    if (node.is_object()) {
      if (node.contains("$ref")) {
        EXPECT_NO_THROW((void)minder::test::resolve(doc, node)) << node.dump();
      }
      for (const auto& [k, v] : node.items()) walk(v);
    } else if (node.is_array()) {
      for (const auto& v : node) walk(v);
    }
  };
  walk(doc);
  for (const auto& key : minder::test::documented_operations(doc, true))
    for (const auto& [status, resp] : minder::test::operation(doc, key)["responses"].items()) {
      if (status[0] != '4' && status[0] != '5') continue;
      const auto& body = minder::test::resolve(doc, resp);
      ASSERT_TRUE(body.contains("content")) << key << " " << status;
      EXPECT_EQ(body["content"]["application/json"]["schema"]["$ref"], "#/components/schemas/Error") << key << " " << status;
    }
}

// Two strangers with a thumbnail each in a new data directory, as the server would have grouped them.
std::filesystem::path data_dir_with_strangers() {
  const auto dir = std::filesystem::temp_directory_path() / ("minder-openapi-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  minder::server::gallery::Gallery gallery(dir / "gallery.sqlite");
  for (float d : {0.f, 1.f}) {
    minder::server::gallery::StrangerSighting sighting;
    sighting.group.centroid = {d, 1 - d};
    sighting.group.members = 1;
    sighting.seen = std::chrono::system_clock::now();
    sighting.thumbnails.push_back({"\x89PNG", "image/png", cv::Mat(56, 46, CV_8U, cv::Scalar(0)), "test"});
    gallery.create_stranger(sighting, 10, 6);
  }
  return dir;
}

std::string jpeg_with_face() {
  cv::Mat img(360, 480, CV_8UC3, cv::Scalar(90, 120, 60));
  minder::core::draw_face(img, cv::Point(240, 180), 110);
  std::vector<uchar> buf;
  cv::imencode(".jpg", img, buf, {cv::IMWRITE_JPEG_QUALITY, 95});
  return {buf.begin(), buf.end()};
}

// Calls operations and checks each answer against the document; remembers what each operation
// answered, so the test can require a success and a failure of every one.
class Prober {
 public:
  Prober(unsigned short port, json doc) : client_(port), doc_(std::move(doc)) {}

  HttpResult call(const std::string& op, const std::string& target, unsigned expect, const std::string& token,
                  const std::string& body = "", const std::string& type = "application/json",
                  std::map<std::string, std::string> headers = {}) {
    const auto space = op.find(' ');
    const auto method = http::string_to_verb(op.substr(0, space));
    if (!token.empty()) headers["Authorization"] = "Bearer " + token;
    const HttpResult r = client_.request(method, target, body, type, headers);
    EXPECT_EQ(r.status, expect) << op << " " << target << " " << body.substr(0, 100) << " -> " << r.body.substr(0, 300);
    check(op, r);
    return r;
  }

  void check(const std::string& op, const HttpResult& r) {
    seen_[op].insert(r.status);
    const json& responses = minder::test::operation(doc_, op)["responses"];
    const std::string status = std::to_string(r.status);
    ASSERT_TRUE(responses.contains(status)) << op << " answered the undocumented status " << status << ": " << r.body;
    const json& documented = minder::test::resolve(doc_, responses[status]);
    const auto content = documented.value("content", json::object());
    if (!content.contains("application/json")) return;
    json body;
    ASSERT_NO_THROW(body = r.json()) << op << " " << status << ": not JSON: " << r.body.substr(0, 200);
    EXPECT_EQ(minder::test::shallow_mismatch(doc_, content["application/json"]["schema"], body), "")
        << op << " " << status << ": " << r.body.substr(0, 300);
  }

  void record(const std::string& op, unsigned status) { seen_[op].insert(status); }
  const std::map<std::string, std::set<unsigned>>& seen() const { return seen_; }
  HttpClient& client() { return client_; }

 private:
  HttpClient client_;
  json doc_;
  std::map<std::string, std::set<unsigned>> seen_;
};

TEST(OpenApi, EveryDocumentedOperationAnswersWithItsDocumentedStatuses) {
  // Drawn faces the Haar cascade finds (live tracks for the track endpoints), simulated PTZ and
  // motors (control), both tokens (auth failures everywhere); a burst large enough for the
  // test's own pace.
  RunningApp app(json{{"source", {{"spec", "synthetic?width=640&height=480&fps=30"}}},
                      {"detector", {{"method", "haar"}}},
                      {"devices", {{"ptz", {{"driver", "sim"}}}, {"motors", {{"driver", "sim"}}}}},
                      {"api", {{"token", kWrite}, {"read_token", kRead}, {"rate_limit_burst", 2000}}}},
                 data_dir_with_strangers());
  const json doc = minder::server::openapi_document();
  Prober p(app.port(), doc);
  const std::string W = kWrite, R = kRead;

  // System, config, meta.
  p.call("GET /api/v1/health", "/api/v1/health", 200, "");
  for (const char* path : {"/api/v1/status", "/api/v1/tracks", "/api/v1/attention", "/api/v1/events", "/api/v1/config",
                           "/api/v1/config/schema", "/api/v1/openapi.json", "/metrics", "/api/v1/objects",
                           "/api/v1/devices", "/api/v1/people", "/api/v1/master", "/api/v1/strangers", "/api/v1/persons"})
    p.call(std::string("GET ") + path, path, 200, R);
  p.call("GET /api/v1/events", "/api/v1/events?since=5", 200, R);
  p.call("GET /api/v1/events", "/api/v1/events?since=soon", 400, R);
  p.call("GET /api/v1/audit", "/api/v1/audit", 200, W);
  p.call("GET /api/v1/audit", "/api/v1/audit?since=soon", 400, W);
  p.call("GET /api/v1/people", "/api/v1/people", 421, R, "", "", {{"Host", "evil.example"}});
  p.call("PATCH /api/v1/config", "/api/v1/config", 200, W, json{{"stream", {{"jpeg_quality", 70}}}}.dump());
  p.call("PATCH /api/v1/config", "/api/v1/config", 400, W, json{{"stream", {{"jpeg_quality", "high"}}}}.dump());
  p.call("PATCH /api/v1/config", "/api/v1/config", 415, W, "quality=70", "text/plain");

  // Objects.
  const auto made = p.call("POST /api/v1/objects", "/api/v1/objects", 201, W, json{{"name", "door"}, {"bearing_deg", 30}}.dump());
  const std::string object = "/api/v1/objects/" + made.json().value("id", std::string("missing"));
  p.call("POST /api/v1/objects", "/api/v1/objects", 400, W, json{{"bearing_deg", 30}}.dump());
  p.call("POST /api/v1/objects", "/api/v1/objects", 415, W, "door", "text/plain");
  p.call("GET /api/v1/objects/{id}", object, 200, R);
  p.call("GET /api/v1/objects/{id}", "/api/v1/objects/nope", 404, R);
  p.call("PATCH /api/v1/objects/{id}", object, 200, W, json{{"name", "front door"}}.dump());
  p.call("PATCH /api/v1/objects/{id}", object, 400, W, json{{"colour", "red"}}.dump());
  p.call("PATCH /api/v1/objects/{id}", "/api/v1/objects/nope", 404, W, json{{"name", "x"}}.dump());
  p.call("DELETE /api/v1/objects/{id}", object, 415, W, "{}");
  p.call("DELETE /api/v1/objects/{id}", object, 204, W);
  p.call("DELETE /api/v1/objects/{id}", object, 404, W);

  // Devices and control (simulated PTZ and motors).
  p.call("GET /api/v1/devices/{name}", "/api/v1/devices/ptz", 200, R);
  p.call("GET /api/v1/devices/{name}", "/api/v1/devices/laser", 404, R);
  p.call("GET /api/v1/control", "/api/v1/control", 200, R);
  p.call("POST /api/v1/control/mode", "/api/v1/control/mode", 200, W, json{{"mode", "manual"}}.dump());
  p.call("POST /api/v1/control/mode", "/api/v1/control/mode", 422, W, json{{"mode", "fly"}}.dump());
  p.call("POST /api/v1/control/mode", "/api/v1/control/mode", 400, W, json{{"mode", 3}}.dump());
  p.call("POST /api/v1/control/ptz", "/api/v1/control/ptz", 200, W, json{{"pan_speed", 5}, {"tilt_speed", 0}}.dump());
  p.call("POST /api/v1/control/ptz", "/api/v1/control/ptz", 422, W, json{{"pan_deg", 500}, {"tilt_deg", 0}}.dump());
  p.call("POST /api/v1/control/wheels", "/api/v1/control/wheels", 200, W,
         json{{"left", 0.1}, {"right", 0.1}, {"duration_ms", 100}}.dump());
  p.call("POST /api/v1/control/wheels", "/api/v1/control/wheels", 400, W, json{{"left", 0.1}}.dump());
  p.call("POST /api/v1/control/wheels", "/api/v1/control/wheels", 422, W,
         json{{"left", 3}, {"right", 0}, {"duration_ms", 100}}.dump());
  p.call("POST /api/v1/control/mode", "/api/v1/control/mode", 200, W, json{{"mode", "auto"}}.dump());
  p.call("POST /api/v1/control/ptz", "/api/v1/control/ptz", 409, W, json{{"pan_speed", 5}, {"tilt_speed", 0}}.dump());
  p.call("POST /api/v1/control/wheels", "/api/v1/control/wheels", 409, W,
         json{{"left", 0.1}, {"right", 0.1}, {"duration_ms", 100}}.dump());
  p.call("POST /api/v1/control/stop", "/api/v1/control/stop", 200, W);

  // People and samples.
  const auto ada = p.call("POST /api/v1/people", "/api/v1/people", 201, W, json{{"name", "Ada"}}.dump());
  const std::string person = "/api/v1/people/" + std::to_string(ada.json().value("id", 0));
  p.call("POST /api/v1/people", "/api/v1/people", 409, W, json{{"name", "Ada"}}.dump());
  p.call("POST /api/v1/people", "/api/v1/people", 400, W, json{{"name", 7}}.dump());
  p.call("POST /api/v1/people", "/api/v1/people", 415, W, "name=Ada", "application/x-www-form-urlencoded");
  p.call("GET /api/v1/people/{id}", person, 200, R);
  p.call("GET /api/v1/people/{id}", "/api/v1/people/999999", 404, R);
  p.call("PATCH /api/v1/people/{id}", person, 200, W, json{{"role", "master"}}.dump());
  p.call("PATCH /api/v1/people/{id}", person, 400, W, json{{"role", "boss"}}.dump());
  p.call("PATCH /api/v1/people/{id}", "/api/v1/people/999999", 404, W, json{{"name", "Eve"}}.dump());
  const auto sample = p.call("POST /api/v1/people/{id}/samples", person + "/samples", 201, W, jpeg_with_face(), "image/jpeg");
  const std::string sample_path = person + "/samples/" + std::to_string(sample.json().value("id", 0));
  p.call("POST /api/v1/people/{id}/samples", person + "/samples", 422, W, std::string(3000, 'x'), "image/jpeg");
  p.call("POST /api/v1/people/{id}/samples", person + "/samples", 415, W, "{}", "application/json");
  p.call("POST /api/v1/people/{id}/samples", "/api/v1/people/999999/samples", 404, W, jpeg_with_face(), "image/jpeg");
  p.call("GET /api/v1/people/{id}/samples", person + "/samples", 200, R);
  p.call("GET /api/v1/people/{id}/samples", "/api/v1/people/999999/samples", 404, R);
  const auto image = p.call("GET /api/v1/people/{id}/samples/{sid}/image", sample_path + "/image", 200, R);
  EXPECT_EQ(image.body, jpeg_with_face());
  p.call("GET /api/v1/people/{id}/samples/{sid}/image", person + "/samples/999999/image", 404, R);

  // Live tracks: the drawn faces bounce and cross, so a track may end between finding it and the
  // request; each track step is retried on a fresh track.
  auto live_track = [&]() -> int {
    for (int i = 0; i < 400; ++i) {
      const auto t = p.client().get("/api/v1/tracks", {{"Authorization", "Bearer " + R}}).json();
      for (const auto& tr : t["tracks"])
        if (tr["state"] == "confirmed") return tr["id"].get<int>();
      std::this_thread::sleep_for(std::chrono::milliseconds(30));
    }
    return -1;
  };
  auto on_live_track = [&](const std::string& op, const std::function<std::string(int)>& target, const std::string& body_key,
                           unsigned expect, unsigned transient) {
    for (int attempt = 0; attempt < 6; ++attempt) {
      const int track = live_track();
      ASSERT_GE(track, 0) << "no confirmed track";
      const std::string t = target(track);
      json body = json::object();
      if (!body_key.empty()) body[body_key] = track;
      if (op.find("identity") != std::string::npos) body = {{"person_id", ada.json().value("id", 0)}};
      if (op.find("from-track") != std::string::npos) body["count"] = 1;
      const auto r = p.client().request(http::string_to_verb(op.substr(0, op.find(' '))), t, body.dump(), "application/json",
                                        {{"Authorization", "Bearer " + W}});
      p.check(op, r);
      if (r.status == expect) return;
      ASSERT_EQ(r.status, transient) << op << ": " << r.body;
    }
    ADD_FAILURE() << op << " never answered " << expect;
  };
  on_live_track("POST /api/v1/people/{id}/samples/from-track", [&](int) { return person + "/samples/from-track"; }, "track_id", 201, 422);
  p.call("POST /api/v1/people/{id}/samples/from-track", person + "/samples/from-track", 404, W, json{{"track_id", 999999}}.dump());
  p.call("POST /api/v1/people/{id}/samples/from-track", person + "/samples/from-track", 400, W, json{{"track_id", "one"}}.dump());
  on_live_track("POST /api/v1/tracks/{id}/identity", [](int t) { return "/api/v1/tracks/" + std::to_string(t) + "/identity"; }, "", 200, 404);
  p.call("POST /api/v1/tracks/{id}/identity", "/api/v1/tracks/999999/identity", 404, W, json{{"person_id", nullptr}}.dump());
  p.call("POST /api/v1/tracks/{id}/identity", "/api/v1/tracks/1/identity", 400, W, json{{"keep_sample", true}}.dump());
  on_live_track("PUT /api/v1/master", [](int) { return std::string("/api/v1/master"); }, "track_id", 200, 404);
  p.call("PUT /api/v1/master", "/api/v1/master", 200, W, json{{"person_id", ada.json().value("id", 0)}}.dump());
  p.call("PUT /api/v1/master", "/api/v1/master", 400, W, json::object().dump());
  p.call("PUT /api/v1/master", "/api/v1/master", 404, W, json{{"track_id", 999999}}.dump());
  p.call("PUT /api/v1/master", "/api/v1/master", 404, W, json{{"laser_track_id", 999999}}.dump());
  p.call("PUT /api/v1/master", "/api/v1/master", 400, W, json{{"laser_track_id", 1}, {"track_id", 1}}.dump());

  // Strangers (the two in the data directory); Ada is the master by now.
  const json strangers = p.client().get("/api/v1/strangers", {{"Authorization", "Bearer " + R}}).json()["strangers"];
  ASSERT_EQ(strangers.size(), 2u);
  const std::string kept = "/api/v1/strangers/" + std::to_string(strangers[0]["id"].get<int>());
  const std::string enrolled = "/api/v1/strangers/" + std::to_string(strangers[1]["id"].get<int>());
  p.call("GET /api/v1/strangers/{id}", kept, 200, R);
  p.call("GET /api/v1/strangers/{id}", "/api/v1/strangers/999999", 404, R);
  p.call("GET /api/v1/strangers/{id}/thumbnails/{tid}", strangers[0]["thumbnails"][0]["href"].get<std::string>(), 200, R);
  p.call("GET /api/v1/strangers/{id}/thumbnails/{tid}", kept + "/thumbnails/999999", 404, R);
  p.call("POST /api/v1/strangers/{id}/enrol", enrolled + "/enrol", 400, W, json{{"name", 3}}.dump());
  p.call("POST /api/v1/strangers/{id}/enrol", enrolled + "/enrol", 409, W, json{{"name", "Ada"}}.dump());
  p.call("POST /api/v1/strangers/{id}/enrol", enrolled + "/enrol", 415, W, "name=Zed", "text/plain");
  p.call("POST /api/v1/strangers/{id}/enrol", "/api/v1/strangers/999999/enrol", 404, W, json{{"name", "Zed"}}.dump());
  p.call("POST /api/v1/strangers/{id}/enrol", enrolled + "/enrol", 201, W, json{{"name", "Zed"}}.dump());
  p.call("DELETE /api/v1/strangers/{id}", kept, 204, W);
  p.call("DELETE /api/v1/strangers/{id}", kept, 404, W);
  p.call("POST /api/v1/strangers/purge", "/api/v1/strangers/purge", 400, W, json{{"not_seen_for_days", "old"}}.dump());
  p.call("POST /api/v1/strangers/purge", "/api/v1/strangers/purge", 415, W, "all", "text/plain");
  p.call("POST /api/v1/strangers/purge", "/api/v1/strangers/purge", 200, W, json{{"not_seen_for_days", 1}}.dump());

  p.call("DELETE /api/v1/people/{id}/samples/{sid}", sample_path, 204, W);
  p.call("DELETE /api/v1/people/{id}/samples/{sid}", sample_path, 404, W);
  p.call("DELETE /api/v1/people/{id}", person, 204, W);
  p.call("DELETE /api/v1/people/{id}", person, 404, W);

  // The stream: an upgrade with the read token gets the hello; without a token, 401.
  {
    minder::test::WsClient ws(app.port(), "/api/v1/stream", {{"Authorization", "Bearer " + R}});
    const json hello = ws.read().json();
    EXPECT_EQ(minder::test::shallow_mismatch(doc, doc["components"]["schemas"]["Hello"], hello), "") << hello.dump();
    p.record("GET /api/v1/stream", 101);
  }
  const auto& upgrade = minder::test::kUpgradeHeaders;
  p.call("GET /api/v1/stream", "/api/v1/stream", 401, "", "", "", upgrade);
  p.call("GET /api/v1/stream", "/api/v1/stream", 403, "wrong-token-9", "", "", upgrade);

  // Auth failures of every operation that needs a token: none → 401, a wrong one → 403, and the
  // read token on a write operation → 403.
  for (const auto& key : minder::test::documented_operations(doc, false)) {
    const auto& op = minder::test::operation(doc, key);
    const std::string access = op.value("x-access", "");
    if (access == "open") continue;
    const std::string target = std::regex_replace(key.substr(key.find(' ') + 1), std::regex("\\{[a-z]+\\}"), "1");
    p.call(key, target, 401, "");
    p.call(key, target, 403, "wrong-token-9");
    if (access == "write") p.call(key, target, 403, R);
  }

  // Every documented operation was called, and answered both a success and a failure.
  for (const auto& key : minder::test::documented_operations(doc, true)) {
    const auto it = p.seen().find(key);
    ASSERT_NE(it, p.seen().end()) << "never called: " << key;
    EXPECT_TRUE(std::any_of(it->second.begin(), it->second.end(), [](unsigned s) { return s < 300; })) << "no success: " << key;
    if (key != "GET /api/v1/health") {
      EXPECT_TRUE(std::any_of(it->second.begin(), it->second.end(), [](unsigned s) { return s >= 400; })) << "no failure: " << key;
    }
  }
}

}  // namespace
