// Who may call what, on a real server: every operation of the served OpenAPI document is called
// with no token, the read token and the write token, with the server bound to 127.0.0.1 and to
// 0.0.0.0 (reached through 127.0.0.1 either way), and each answer's class is checked against the
// operation's access level: refused (401 without a token, 403 with one that does not allow it)
// or let through (anything but 401/403). Path parameters are a real person's id or dummies: a
// 404 from the handler is as good a proof of being let through as a 200.
#include "support/api_probe.hpp"
#include "support/app_fixture.hpp"
#include "support/http_client.hpp"

#include <minder/server/config/config_store.hpp>
#include <minder/server/config_error.hpp>

#include <gtest/gtest.h>

#include <regex>

namespace {

namespace http = boost::beast::http;
using minder::test::HttpClient;
using minder::test::HttpResult;
using nlohmann::json;

const std::string kWrite = "write-token-walk";
const std::string kRead = "read-token-walk";

enum class Expect { through, unauthorized, forbidden };

struct Setting {
  const char* name;
  std::string listen;
  std::optional<std::string> write, read;
};

void PrintTo(const Setting& s, std::ostream* os) { *os << s.name; }

// What an operation of `access` should answer a caller holding `token` ("" = none).
Expect expected(const Setting& s, const std::string& access, const std::string& token) {
  const bool network = s.listen.rfind("127.", 0) != 0;
  if (access == "open") return Expect::through;
  const bool reads_need = network || s.read;
  const bool writes_need = network || s.write;
  if (access == "read" && !reads_need) return Expect::through;
  if (access == "write" && !writes_need) return Expect::through;
  if (token.empty()) return Expect::unauthorized;
  if (token == kWrite) return Expect::through;
  return access == "read" ? Expect::through : Expect::forbidden;
}

// Calls one operation the way its document describes it: a JSON body "{}" (or a few bytes of a
// "JPEG" for sample uploads) in a media type it takes, an upgrade for the stream.
HttpResult call(HttpClient& c, const json& doc, const std::string& key, const std::string& target, const std::string& token) {
  const auto& op = minder::test::operation(doc, key);
  std::map<std::string, std::string> headers;
  if (!token.empty()) headers["Authorization"] = "Bearer " + token;
  if (op.value("x-websocket", false)) {
    headers.insert(minder::test::kUpgradeHeaders.begin(), minder::test::kUpgradeHeaders.end());
    return c.request(http::verb::get, target, "", "", headers);
  }
  std::string body, type;
  if (op.contains("requestBody")) {
    const auto& content = op["requestBody"]["content"];
    type = content.contains("application/json") ? "application/json" : content.begin().key();
    body = type == "application/json" ? "{}" : std::string("\xFF\xD8\xFF not a picture");
    if (type == "multipart/form-data") type = "image/jpeg";
  }
  return c.request(http::string_to_verb(key.substr(0, key.find(' '))), target, body, type, headers);
}

class ApiAccess : public ::testing::TestWithParam<Setting> {};

TEST_P(ApiAccess, EveryOperationAnswersEachCallerAsItsAccessLevelSays) {
  const Setting& s = GetParam();
  json api = {{"listen", s.listen}};
  if (s.write) api["token"] = *s.write;
  if (s.read) api["read_token"] = *s.read;
  minder::test::RunningApp app(json{{"api", api}, {"detector", {{"method", "haar"}}}});
  HttpClient c(app.port());
  const std::map<std::string, std::string> admin = s.write ? std::map<std::string, std::string>{{"Authorization", "Bearer " + kWrite}}
                                                           : std::map<std::string, std::string>{};
  const auto served = c.get("/api/v1/openapi.json", admin);
  ASSERT_EQ(served.status, 200u) << served.body;
  const json doc = served.json();
  const auto ada = c.request(http::verb::post, "/api/v1/people", json{{"name", "Ada"}}.dump(), "application/json", admin);
  ASSERT_EQ(ada.status, 201u) << ada.body;
  const std::string person = std::to_string(ada.json()["id"].get<int>());

  std::vector<std::string> tokens = {""};
  if (s.read) tokens.push_back(kRead);
  if (s.write) tokens.push_back(kWrite);
  int calls = 0;
  for (const auto& key : minder::test::documented_operations(doc, true)) {
    const std::string access = minder::test::operation(doc, key).value("x-access", "");
    ASSERT_TRUE(access == "open" || access == "read" || access == "write") << key;
    std::string target = std::regex_replace(key.substr(key.find(' ') + 1), std::regex("\\{id\\}"), person);
    target = std::regex_replace(target, std::regex("\\{[a-z]+\\}"), "1");
    // Deletions last among a caller's calls would be tidier, but the rule does not care what the
    // handler answers: a person deleted by one call makes the next one's answer a 404.
    for (const auto& token : tokens) {
      const HttpResult r = call(c, doc, key, target, token);
      ++calls;
      const std::string who = key + " by " + (token.empty() ? "nobody" : token) + " (" + s.name + ")";
      switch (expected(s, access, token)) {
        case Expect::through:
          EXPECT_TRUE(r.status != 401 && r.status != 403) << who << " -> " << r.status << " " << r.body.substr(0, 200);
          break;
        case Expect::unauthorized: EXPECT_EQ(r.status, 401u) << who << " " << r.body.substr(0, 200); break;
        case Expect::forbidden: EXPECT_EQ(r.status, 403u) << who << " " << r.body.substr(0, 200); break;
      }
      EXPECT_NE(r.status, 500u) << who << " " << r.body.substr(0, 200);
    }
  }
  EXPECT_GE(calls, static_cast<int>(minder::test::documented_operations(doc, true).size() * tokens.size()));
}

INSTANTIATE_TEST_SUITE_P(
    Binds, ApiAccess,
    ::testing::Values(Setting{"loopback_open", "127.0.0.1:0", std::nullopt, std::nullopt},
                      Setting{"loopback_write_token", "127.0.0.1:0", kWrite, std::nullopt},
                      Setting{"loopback_both_tokens", "127.0.0.1:0", kWrite, kRead},
                      Setting{"any_write_token", "0.0.0.0:0", kWrite, std::nullopt},
                      Setting{"any_both_tokens", "0.0.0.0:0", kWrite, kRead}),
    [](const ::testing::TestParamInfo<Setting>& p) { return std::string(p.param.name); });

std::string error_key(const json& layer) {
  try {
    minder::server::ConfigStore(layer, {}, std::nullopt);
  } catch (const minder::server::ConfigError& e) {
    return e.key;
  }
  return "<no error>";
}

TEST(ApiAccessConfig, StartUpRefusesANetworkBindWithoutTokenAndAViewerTokenAlone) {
  EXPECT_EQ(error_key({{"api", {{"listen", "0.0.0.0:8080"}}}}), "api.listen");
  EXPECT_EQ(error_key({{"api", {{"listen", "0.0.0.0:8080"}, {"read_token", kRead}}}}), "api.listen");
  EXPECT_EQ(error_key({{"api", {{"read_token", kRead}}}}), "api.read_token");
  EXPECT_EQ(error_key({{"api", {{"token", kWrite}, {"read_token", kWrite}}}}), "api.read_token");
  EXPECT_EQ(error_key({{"api", {{"listen", "0.0.0.0:8080"}, {"token", kWrite}, {"read_token", kRead}}}}), "<no error>");
  EXPECT_EQ(error_key({{"api", {{"allowed_hosts", {"robot local"}}}}}), "api.allowed_hosts[0]");
}

}  // namespace
