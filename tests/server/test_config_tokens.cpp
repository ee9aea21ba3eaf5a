// Tokens in the config are kept hashed ("sha256:<hex>"): a token set by PATCH never reaches the
// overrides file, the effective config or GET /api/v1/config as text; the reader takes a plain
// token (a hand-written file) or the hashed form, and either one grants its role.
#include <minder/api/access.hpp>
#include <minder/server/config/api_config.hpp>
#include <minder/server/config/config_store.hpp>
#include <minder/server/config_error.hpp>

#include "support/app_fixture.hpp"
#include "support/http_client.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace {

using minder::api::Role;
using minder::server::ConfigError;
using minder::server::ConfigStore;
using nlohmann::json;
namespace fs = std::filesystem;

constexpr const char* kWrite = "write-token-plain-1";
constexpr const char* kRead = "read-token-plain-1";

fs::path fresh_dir(const std::string& name) {
  auto dir = fs::temp_directory_path() / ("minder-tokens-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

Role role_of(const ConfigStore& store, const std::string& bearer) {
  return minder::server::access_rules(store.typed()->api, false).identify(bearer).role;
}

TEST(ConfigTokens, HashedFormIsSha256HexAndParsesBack) {
  // SHA-256("abc"), the FIPS 180-2 test vector.
  const std::string abc = "sha256:ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad";
  EXPECT_EQ(minder::api::hashed_token("abc"), abc);
  EXPECT_EQ(minder::api::hashed_token(abc), abc);  // already hashed: unchanged
  EXPECT_TRUE(minder::api::is_hashed_token(abc));
  EXPECT_EQ(minder::api::configured_digest(abc), minder::api::sha256("abc"));
  EXPECT_EQ(minder::api::configured_digest("abc"), minder::api::sha256("abc"));
  EXPECT_FALSE(minder::api::is_hashed_token("sha256:abc"));
  EXPECT_TRUE(minder::api::malformed_hashed_token("sha256:abc"));
  EXPECT_TRUE(minder::api::malformed_hashed_token(abc.substr(0, 70) + "G"));
  EXPECT_FALSE(minder::api::malformed_hashed_token("a-plain-token"));
}

TEST(ConfigTokens, APatchedTokenIsPersistedAndKeptOnlyHashed) {
  const auto dir = fresh_dir("patch");
  const auto overrides = dir / "config.json";
  {
    ConfigStore store(json::object(), json::object(), overrides);
    store.patch({{"api", {{"token", kWrite}, {"read_token", kRead}}}});
    EXPECT_EQ(store.get()["api"]["token"], minder::api::hashed_token(kWrite));
    EXPECT_EQ(store.get()["api"]["read_token"], minder::api::hashed_token(kRead));
    EXPECT_EQ(store.get().dump().find("plain"), std::string::npos);
    EXPECT_EQ(role_of(store, kWrite), Role::write);
    EXPECT_EQ(role_of(store, kRead), Role::read);
    // The hash itself is no token: sent as a bearer token it is just a wrong one.
    EXPECT_EQ(role_of(store, minder::api::hashed_token(kWrite)), Role::invalid);
  }
  const std::string file = slurp(overrides);
  EXPECT_EQ(file.find("plain"), std::string::npos) << file;
  EXPECT_NE(file.find(minder::api::hashed_token(kWrite)), std::string::npos) << file;
  // Restarted on the persisted file: the hashed tokens still grant their roles.
  ConfigStore again(json::object(), json::object(), overrides);
  EXPECT_EQ(role_of(again, kWrite), Role::write);
  EXPECT_EQ(role_of(again, kRead), Role::read);
  fs::remove_all(dir);
}

TEST(ConfigTokens, AHandWrittenFileMayHoldThePlainOrTheHashedToken) {
  const ConfigStore plain({{"api", {{"token", kWrite}}}}, json::object(), std::nullopt);
  EXPECT_EQ(role_of(plain, kWrite), Role::write);
  EXPECT_EQ(plain.get()["api"]["token"], minder::api::hashed_token(kWrite));
  const ConfigStore hashed({{"api", {{"token", minder::api::hashed_token(kWrite)}}}}, json::object(), std::nullopt);
  EXPECT_EQ(role_of(hashed, kWrite), Role::write);
  EXPECT_EQ(role_of(hashed, "write-token-plain-2"), Role::invalid);
}

TEST(ConfigTokens, APlainTokenInTheOverridesFileIsReplacedByItsHash) {
  const auto dir = fresh_dir("rewrite");
  const auto overrides = dir / "config.json";
  std::ofstream(overrides) << json{{"api", {{"token", kWrite}}}, {"stream", {{"jpeg_quality", 61}}}}.dump();
  const ConfigStore store(json::object(), json::object(), overrides);
  EXPECT_EQ(role_of(store, kWrite), Role::write);
  const auto file = json::parse(slurp(overrides));
  EXPECT_EQ(file["api"]["token"], minder::api::hashed_token(kWrite));
  EXPECT_EQ(file["stream"]["jpeg_quality"], 61);
  fs::remove_all(dir);
}

TEST(ConfigTokens, RulesApplyToTheTokenGivenNotToItsHash) {
  const auto key = [](const json& layer) {
    try {
      ConfigStore store(layer, json::object(), std::nullopt);
    } catch (const ConfigError& e) {
      return e.key;
    }
    return std::string("<no error>");
  };
  EXPECT_EQ(key({{"api", {{"token", "short"}}}}), "api.token");  // minLength 8 of the plain text
  EXPECT_EQ(key({{"api", {{"token", "sha256:not-hex"}}}}), "api.token");
  EXPECT_EQ(key({{"api", {{"token", kWrite}, {"read_token", "sha256:0123"}}}}), "api.read_token");
  // The read token must differ from the write token, whichever form each is given in.
  EXPECT_EQ(key({{"api", {{"token", kWrite}, {"read_token", minder::api::hashed_token(kWrite)}}}}), "api.read_token");
  ConfigStore store({{"api", {{"token", kWrite}}}}, json::object(), std::nullopt);
  try {
    store.patch({{"api", {{"read_token", kWrite}}}});
    ADD_FAILURE() << "a read token equal to the write token was accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key, "api.read_token");
  }
}

TEST(ConfigTokens, TheApiNeverShowsOrStoresAPatchedToken) {
  const auto dir = fresh_dir("api");
  {
    minder::test::RunningApp app(json{{"api", {{"token", kWrite}}}}, dir);
    minder::test::HttpClient c(app.port());
    const std::map<std::string, std::string> w = {{"Authorization", std::string("Bearer ") + kWrite}};
    const auto patched = c.patch_json("/api/v1/config", {{"api", {{"read_token", kRead}}}}, w);
    ASSERT_EQ(patched.status, 200u) << patched.body;
    EXPECT_EQ(patched.body.find(kRead), std::string::npos);
    const auto got = c.get("/api/v1/config", {{"Authorization", std::string("Bearer ") + kRead}});
    ASSERT_EQ(got.status, 200u) << got.body;
    EXPECT_EQ(got.body.find(kRead), std::string::npos);
    EXPECT_EQ(got.body.find(kWrite), std::string::npos);
    EXPECT_EQ(c.get("/api/v1/people", {{"Authorization", "Bearer not-the-read-token"}}).status, 403u);
  }
  const std::string file = slurp(dir / "config.json");
  EXPECT_EQ(file.find(kRead), std::string::npos) << file;
  EXPECT_NE(file.find(minder::api::hashed_token(kRead)), std::string::npos) << file;
  fs::remove_all(dir);
}

}  // namespace
