// The system endpoints of a real server on 127.0.0.1: health, status, config, errors, static files.
#include "support/app_fixture.hpp"
#include "support/http_client.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <thread>

namespace {

using minder::test::HttpClient;
using minder::test::RunningApp;
using nlohmann::json;
namespace http = boost::beast::http;
namespace fs = std::filesystem;

json wait_for_status(HttpClient& c, const std::function<bool(const json&)>& done) {
  json s;
  for (int i = 0; i < 200; ++i) {
    s = c.get("/api/v1/status").json();
    if (done(s)) return s;
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
  }
  return s;
}

TEST(ApiSystem, HealthAndStatusDescribeARunningServer) {
  RunningApp app;
  HttpClient c(app.port());
  const auto h = c.get("/api/v1/health");
  ASSERT_EQ(h.status, 200u);
  EXPECT_EQ(h.headers.at("Content-Type"), "application/json");
  EXPECT_EQ(h.json()["status"], "ok");
  EXPECT_EQ(h.json()["version"], MINDER_VERSION);
  const json s = wait_for_status(c, [](const json& j) { return j["frames"]["processed"].get<int>() >= 5; });
  EXPECT_GE(s["frames"]["processed"].get<int>(), 5);
  EXPECT_EQ(s["source"]["state"], "running");
  EXPECT_NE(s["source"]["description"].get<std::string>().find("synthetic"), std::string::npos);
  EXPECT_TRUE(s.contains("stages_ms"));
  EXPECT_TRUE(s["devices"].is_array());
  const json t = c.get("/api/v1/tracks").json();
  EXPECT_EQ(t["type"], "tracks");
  EXPECT_GT(t["seq"].get<int>(), 0);
}

TEST(ApiSystem, ConfigPatchIsValidatedAppliedAndPersisted) {
  RunningApp app;
  HttpClient c(app.port());
  EXPECT_EQ(c.get("/api/v1/config").json()["stream"]["jpeg_quality"], 75);

  const auto ok = c.patch_json("/api/v1/config", {{"stream", {{"jpeg_quality", 55}}}});
  ASSERT_EQ(ok.status, 200u) << ok.body;
  EXPECT_EQ(ok.json()["changed"], json::array({"stream.jpeg_quality"}));
  EXPECT_EQ(c.get("/api/v1/config").json()["stream"]["jpeg_quality"], 55);
  std::ifstream persisted(app.data_dir() / "config.json");
  ASSERT_TRUE(persisted);
  EXPECT_EQ(json::parse(persisted)["stream"]["jpeg_quality"], 55);

  const auto unknown = c.patch_json("/api/v1/config", {{"stream", {{"jpeg_qualty", 50}}}});
  EXPECT_EQ(unknown.status, 400u);
  EXPECT_EQ(unknown.json()["error"]["code"], "invalid_config");
  EXPECT_EQ(unknown.json()["error"]["field"], "stream.jpeg_qualty");

  const auto wrong_type = c.patch_json("/api/v1/config", {{"stream", {{"jpeg_quality", "high"}}}});
  EXPECT_EQ(wrong_type.status, 400u);
  EXPECT_EQ(wrong_type.json()["error"]["field"], "stream.jpeg_quality");

  const auto bad_source = c.patch_json("/api/v1/config", {{"source", {{"spec", "webcam:0"}}}});
  EXPECT_EQ(bad_source.status, 400u);
  EXPECT_EQ(bad_source.json()["error"]["field"], "source.spec");

  const auto bad_json = c.request(http::verb::patch, "/api/v1/config", "{\"stream\":", "application/json");
  EXPECT_EQ(bad_json.status, 400u);
  EXPECT_EQ(bad_json.json()["error"]["code"], "bad_json");

  const auto wrong_ct = c.request(http::verb::patch, "/api/v1/config", "jpeg_quality=5", "text/plain");
  EXPECT_EQ(wrong_ct.status, 415u);

  // None of the rejected patches changed anything.
  EXPECT_EQ(c.get("/api/v1/config").json()["stream"]["jpeg_quality"], 55);
}

TEST(ApiSystem, ASourceChangeRestartsCapture) {
  RunningApp app;
  HttpClient c(app.port());
  const auto r = c.patch_json("/api/v1/config", {{"source", {{"spec", "synthetic?width=96&height=64&fps=50"}}}});
  ASSERT_EQ(r.status, 200u) << r.body;
  json t;
  for (int i = 0; i < 200 && (t = c.get("/api/v1/tracks").json()).value("width", 0) != 96; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_EQ(t["width"], 96);
  EXPECT_EQ(t["height"], 64);
}

TEST(ApiSystem, ErrorsAreJsonWithTheRightStatus) {
  RunningApp app(json{{"api", {{"max_body_bytes", 1024}}}});
  HttpClient c(app.port());
  const auto missing = c.get("/api/v1/nothing");
  EXPECT_EQ(missing.status, 404u);
  EXPECT_EQ(missing.json()["error"]["code"], "not_found");
  const auto method = c.request(http::verb::delete_, "/api/v1/health");
  EXPECT_EQ(method.status, 405u);
  EXPECT_EQ(method.headers.at("Allow"), "GET");
  const auto huge = c.request(http::verb::patch, "/api/v1/config", std::string(4096, ' '), "application/json");
  EXPECT_EQ(huge.status, 413u);
  EXPECT_EQ(huge.json()["error"]["code"], "payload_too_large");
  std::string deep(100, '[');
  deep += std::string(100, ']');
  const auto nested = c.request(http::verb::patch, "/api/v1/config", deep, "application/json");
  EXPECT_EQ(nested.status, 400u);
}

TEST(ApiSystem, TokensGuardMutationsAndAreNeverShown) {
  RunningApp app(json{{"api", {{"token", "s3cret-token"}}}});
  HttpClient c(app.port());
  const json patch = {{"stream", {{"jpeg_quality", 60}}}};
  EXPECT_EQ(c.patch_json("/api/v1/config", patch).status, 401u);
  EXPECT_EQ(c.patch_json("/api/v1/config", patch, {{"Authorization", "Bearer wrong-token"}}).status, 403u);
  EXPECT_EQ(c.patch_json("/api/v1/config", patch, {{"Authorization", "Bearer s3cret-token"}}).status, 200u);
  const auto cfg = c.get("/api/v1/config");
  EXPECT_EQ(cfg.status, 200u);
  EXPECT_EQ(cfg.json()["api"]["token"], "***");
  EXPECT_EQ(cfg.body.find("s3cret"), std::string::npos);
}

TEST(ApiSystem, StaticFilesCannotEscapeTheWebRoot) {
  const fs::path root = fs::temp_directory_path() / ("minder-web-" + std::to_string(::getpid()));
  fs::create_directories(root / "sub");
  std::ofstream(root / "index.html") << "<h1>dash</h1>";
  std::ofstream(root / "sub" / "app.js") << "export {};";
  std::ofstream(root.parent_path() / "minder-secret.txt") << "secret";
  fs::remove(root / "escape.txt");
  fs::create_symlink(root.parent_path() / "minder-secret.txt", root / "escape.txt");
  {
    RunningApp app(json{{"api", {{"web_root", root.string()}}}});
    HttpClient c(app.port());
    const auto index = c.get("/");
    EXPECT_EQ(index.status, 200u);
    EXPECT_EQ(index.body, "<h1>dash</h1>");
    EXPECT_EQ(index.headers.at("Content-Type"), "text/html; charset=utf-8");
    EXPECT_EQ(c.get("/sub/app.js").headers.at("Content-Type"), "text/javascript; charset=utf-8");
    for (const char* evil : {"/../minder-secret.txt", "/%2e%2e/minder-secret.txt", "/sub/%2E%2E/%2e%2e/minder-secret.txt",
                             "/escape.txt", "/sub/..%2f..%2fminder-secret.txt", "/%00"}) {
      const auto r = c.get(evil);
      EXPECT_NE(r.status, 200u) << evil;
      EXPECT_EQ(r.body.find("secret\""), std::string::npos) << evil;
      EXPECT_NE(r.body, "secret") << evil;
    }
  }
  fs::remove_all(root);
  fs::remove(root.parent_path() / "minder-secret.txt");
}

}  // namespace
