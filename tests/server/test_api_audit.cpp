// The audit log on a real server: enrolment, deletions and config changes are written to
// DATA_DIR/audit.jsonl with who made them (role and token fingerprint), what and how it ended;
// reads and refused requests are not; no token's text reaches the audit log, the event log or
// the server's own log; the entries survive a restart and are served to the write token only.
#include "support/app_fixture.hpp"
#include "support/http_client.hpp"

#include <minder/api/access.hpp>

#include <gtest/gtest.h>

#include <fstream>

namespace {

namespace http = boost::beast::http;
using minder::test::HttpClient;
using minder::test::RunningApp;
using nlohmann::json;

std::string file_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), {}};
}

std::vector<json> lines(const std::filesystem::path& p) {
  std::vector<json> out;
  std::ifstream in(p);
  for (std::string line; std::getline(in, line);) out.push_back(json::parse(line));
  return out;
}

const std::string kWrite = "write-token-audit-1";
const std::string kRead = "read-token-audit-1";
const std::string kNewRead = "read-token-audit-2";

TEST(ApiAudit, ChangesAreRecordedWithTheirCallerAndNoTokenIsWrittenAnywhere) {
  const auto dir = std::filesystem::temp_directory_path() / ("minder-audit-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  testing::internal::CaptureStderr();
  {
    RunningApp app(json{{"api", {{"token", kWrite}, {"read_token", kRead}}}, {"detector", {{"method", "haar"}}}, {"log_level", "trace"}},
                   dir);
    HttpClient c(app.port());
    const std::map<std::string, std::string> w = {{"Authorization", "Bearer " + kWrite}};
    const std::map<std::string, std::string> r = {{"Authorization", "Bearer " + kRead}};
    const auto ada = c.request(http::verb::post, "/api/v1/people", json{{"name", "Ada"}}.dump(), "application/json", w);
    ASSERT_EQ(ada.status, 201u) << ada.body;
    const std::string person = "/api/v1/people/" + std::to_string(ada.json()["id"].get<int>());
    EXPECT_EQ(c.request(http::verb::post, person + "/samples", std::string(300, 'x'), "image/jpeg", w).status, 422u);
    EXPECT_EQ(c.request(http::verb::delete_, person + "/samples/77", "", "", w).status, 404u);
    // Not audited: reads, refused tokens, and changes outside people and config.
    EXPECT_EQ(c.get("/api/v1/people", r).status, 200u);
    EXPECT_EQ(c.request(http::verb::post, "/api/v1/people", json{{"name", "Eve"}}.dump(), "application/json", r).status, 403u);
    EXPECT_EQ(c.request(http::verb::post, "/api/v1/people", json{{"name", "Eve"}}.dump(), "application/json").status, 401u);
    EXPECT_EQ(c.request(http::verb::post, "/api/v1/objects", json{{"name", "door"}, {"bearing_deg", 3}}.dump(), "application/json", w).status,
              201u);
    // A config change that sets a new token: its text must not be recorded either.
    EXPECT_EQ(c.patch_json("/api/v1/config", {{"api", {{"read_token", kNewRead}}}}, w).status, 200u);
    EXPECT_EQ(c.request(http::verb::delete_, person, "", "", w).status, 204u);

    const auto entries = lines(dir / "audit.jsonl");
    const std::vector<std::pair<std::string, std::string>> expected = {
        {"POST", "/api/v1/people"}, {"POST", person + "/samples"}, {"DELETE", person + "/samples/77"},
        {"PATCH", "/api/v1/config"}, {"DELETE", person}};
    const std::vector<unsigned> statuses = {201, 422, 404, 200, 204};
    ASSERT_EQ(entries.size(), expected.size()) << file_text(dir / "audit.jsonl");
    for (std::size_t i = 0; i < entries.size(); ++i) {
      EXPECT_EQ(entries[i]["method"], expected[i].first) << i;
      EXPECT_EQ(entries[i]["path"], expected[i].second) << i;
      EXPECT_EQ(entries[i]["status"], statuses[i]) << i;
      EXPECT_EQ(entries[i]["role"], "write") << i;
      EXPECT_EQ(entries[i]["token"], minder::api::token_fingerprint(kWrite)) << i;
      EXPECT_TRUE(entries[i]["time"].is_string() && entries[i]["time"].get<std::string>().back() == 'Z') << i;
    }

    // Served to the write token only, with the same entries.
    EXPECT_EQ(c.get("/api/v1/audit", {{"Authorization", "Bearer " + kNewRead}}).status, 403u);
    EXPECT_EQ(c.get("/api/v1/audit").status, 401u);
    const json page = c.get("/api/v1/audit?since=3", w).json();
    ASSERT_EQ(page["events"].size(), 2u) << page.dump();
    EXPECT_EQ(page["events"][0]["path"], "/api/v1/config");
    EXPECT_EQ(page["events"][0]["event_id"], 4);
    EXPECT_EQ(page["next"], 5);

    const std::string events = c.get("/api/v1/events", w).body;
    for (const auto& token : {kWrite, kRead, kNewRead}) {
      EXPECT_EQ(file_text(dir / "audit.jsonl").find(token), std::string::npos) << token;
      EXPECT_EQ(events.find(token), std::string::npos) << token;
      EXPECT_EQ(c.get("/api/v1/config", w).body.find(token), std::string::npos) << token;
    }
  }
  const std::string log = testing::internal::GetCapturedStderr();
  EXPECT_NE(log.find("listening on"), std::string::npos) << "the server's log was captured";
  for (const auto& token : {kWrite, kRead, kNewRead}) EXPECT_EQ(log.find(token), std::string::npos) << token;

  // After a restart on the same data directory the entries are read back and new ones follow.
  // The PATCHed read token is dropped: the fixture gives the write token in the command-line
  // layer, which is checked after the data directory's overrides.
  std::filesystem::remove(dir / "config.json");
  // A line torn by a power loss at the end: skipped, and the next entry starts a line of its own.
  std::ofstream(dir / "audit.jsonl", std::ios::app) << R"({"time":"torn)";
  {
    RunningApp app(json{{"api", {{"token", kWrite}}}, {"detector", {{"method", "haar"}}}}, dir);
    HttpClient c(app.port());
    const std::map<std::string, std::string> w = {{"Authorization", "Bearer " + kWrite}};
    EXPECT_EQ(c.request(http::verb::post, "/api/v1/people", json{{"name", "Bo"}}.dump(), "application/json", w).status, 201u);
    const json page = c.get("/api/v1/audit", w).json();
    ASSERT_EQ(page["events"].size(), 6u) << page.dump();
    EXPECT_EQ(page["events"][5]["event_id"], 6);
    EXPECT_EQ(page["events"][5]["path"], "/api/v1/people");
    EXPECT_NE(file_text(dir / "audit.jsonl").find("}\n{\"time\":\"torn\n{"), std::string::npos) << file_text(dir / "audit.jsonl");
  }
  {
    RunningApp app(json{{"api", {{"token", kWrite}}}, {"detector", {{"method", "haar"}}}}, dir);
    HttpClient c(app.port());
    EXPECT_EQ(c.get("/api/v1/audit", {{"Authorization", "Bearer " + kWrite}}).json()["events"].size(), 6u);
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
