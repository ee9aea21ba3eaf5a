#include <minder/server/config/config_store.hpp>
#include <minder/server/config/schema.hpp>
#include <minder/server/config_error.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace {

using minder::server::ConfigError;
using minder::server::ConfigStore;
using nlohmann::json;
namespace fs = std::filesystem;

std::string error_key(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.key;
  }
  return "<no error>";
}

fs::path temp_path(const std::string& name) {
  auto dir = fs::temp_directory_path() / ("minder-config-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}

TEST(ConfigSchema, EveryFragmentParsesAndDefaultsAreValid) {
  const json& schema = minder::server::config_schema();
  ASSERT_TRUE(schema["properties"].contains("api"));
  const json defaults = minder::server::with_defaults(schema, json::object());
  EXPECT_NO_THROW(minder::server::validate(schema, defaults));
  EXPECT_EQ(defaults["api"]["listen"], "127.0.0.1:8080");
  EXPECT_EQ(defaults["log_level"], "info");
}

TEST(ConfigSchema, EveryLeafHasADefaultAndADescription) {
  std::function<void(const json&, const std::string&)> walk = [&](const json& s, const std::string& path) {
    if (s.contains("properties")) {
      for (const auto& [k, child] : s["properties"].items()) walk(child, path.empty() ? k : path + "." + k);
      return;
    }
    EXPECT_TRUE(s.contains("default")) << path;
    EXPECT_TRUE(s.contains("description")) << path;
  };
  walk(minder::server::config_schema(), "");
}

TEST(ConfigStore, RejectsUnknownKeysAndBadValuesNamingTheKey) {
  EXPECT_EQ(error_key([] { ConfigStore({{"api", {{"lisen", "x"}}}}, {}, std::nullopt); }), "api.lisen");
  EXPECT_EQ(error_key([] { ConfigStore({{"bogus", 1}}, {}, std::nullopt); }), "bogus");
  EXPECT_EQ(error_key([] { ConfigStore({{"api", {{"io_threads", 0}}}}, {}, std::nullopt); }), "api.io_threads");
  EXPECT_EQ(error_key([] { ConfigStore({{"api", {{"listen", 8080}}}}, {}, std::nullopt); }), "api.listen");
  EXPECT_EQ(error_key([] { ConfigStore({}, {{"log_level", "loud"}}, std::nullopt); }), "log_level");
  EXPECT_EQ(error_key([] { ConfigStore({{"api", {{"cors_origins", {""}}}}}, {}, std::nullopt); }), "api.cors_origins[0]");
}

TEST(ConfigStore, LayersApplyInOrderWithTheCommandLineLast) {
  ConfigStore store({{"log_level", "debug"}, {"api", {{"listen", "127.0.0.1:9000"}}}},
                    {{"api", {{"listen", "127.0.0.1:0"}}}}, std::nullopt);
  const json c = store.get();
  EXPECT_EQ(c["log_level"], "debug");
  EXPECT_EQ(c["api"]["listen"], "127.0.0.1:0");
  EXPECT_EQ(c["api"]["max_body_bytes"], 8388608);  // untouched keys keep their defaults
}

TEST(ConfigStore, PatchValidatesPersistsAndNotifies) {
  const auto path = temp_path("overrides.json");
  fs::remove(path);
  int notified = 0;
  {
    ConfigStore store({}, {}, path);
    store.on_change([&](const minder::server::ConfigChange& change) {
      ++notified;
      EXPECT_EQ(change.before->document["stream"]["jpeg_quality"], 75);
      EXPECT_EQ(change.after->document["stream"]["jpeg_quality"], 60);
      EXPECT_TRUE(change.of(&minder::server::Config::stream));
      EXPECT_TRUE(change.of(&minder::server::Config::api));
      EXPECT_FALSE(change.of(&minder::server::Config::control));
      EXPECT_FALSE(change.of(&minder::server::Config::tracking));
    });
    const auto r = store.patch({{"stream", {{"jpeg_quality", 60}}}, {"api", {{"listen", "127.0.0.1:0"}}}});
    EXPECT_EQ(r.changed, (std::vector<std::string>{"api.listen", "stream.jpeg_quality"}));
    EXPECT_EQ(r.restart_required, (std::vector<std::string>{"api.listen"}));
    EXPECT_EQ(store.get()["stream"]["jpeg_quality"], 60);
  }
  EXPECT_EQ(notified, 1);
  // A new store over the same data directory starts from the persisted overrides.
  ConfigStore reopened({}, {}, path);
  EXPECT_EQ(reopened.get()["stream"]["jpeg_quality"], 60);
  // null resets a key to its default, and the reset is persisted too.
  reopened.patch({{"stream", {{"jpeg_quality", nullptr}}}});
  EXPECT_EQ(ConfigStore({}, {}, path).get()["stream"]["jpeg_quality"], 75);
}

TEST(ConfigStore, RejectedPatchChangesNothing) {
  const auto path = temp_path("rejected.json");
  fs::remove(path);
  ConfigStore store({}, {}, path);
  const json before = store.get();
  EXPECT_EQ(error_key([&] { store.patch({{"stream", {{"jpeg_quality", 1000}}}}); }), "stream.jpeg_quality");
  EXPECT_EQ(error_key([&] { store.patch({{"stream", {{"nope", nullptr}}}}); }), "stream.nope");
  EXPECT_EQ(error_key([&] { store.patch(json::array()); }), "");
  EXPECT_EQ(store.get(), before);
  EXPECT_FALSE(fs::exists(path));
}

TEST(ConfigFile, BadFilesAreReportedClearly) {
  const auto path = temp_path("bad.json");
  std::ofstream(path) << "{\"api\": ";
  try {
    (void)minder::server::load_config_file(path);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("not valid JSON"), std::string::npos);
  }
  EXPECT_THROW((void)minder::server::load_config_file(temp_path("missing.json")), ConfigError);
}

}  // namespace

// A pattern is checked by a backtracking regex whose depth grows with the text: a megabyte-long
// value is refused naming its key, never followed into a stack overflow.
TEST(ConfigStore, RefusesAValueTooLongForItsPatternNamingTheKey) {
  ConfigStore store({}, {}, std::nullopt);
  const json before = store.get();
  const std::string huge(1u << 20, 'a');
  EXPECT_EQ(error_key([&] { store.patch({{"mqtt", {{"robot_id", huge}}}}); }), "mqtt.robot_id");
  EXPECT_EQ(error_key([&] { store.patch({{"api", {{"listen", huge + ":8080"}}}}); }), "api.listen");
  EXPECT_EQ(store.get(), before);
  const std::string longest(4096, 'a');  // still checked against the pattern, and accepted
  EXPECT_EQ(store.patch({{"mqtt", {{"robot_id", longest}}}}).config["mqtt"]["robot_id"], longest);
}

// nlohmann::json reports a number beyond a double's range as out_of_range, not as a parse error:
// still a config file that is not valid JSON, reported as such.
TEST(ConfigFile, ANumberBeyondADoubleIsReportedAsBadJson) {
  const auto path = temp_path("huge-number.json");
  std::ofstream(path) << R"({"stream": {"max_frame_fps": 1e309}})";
  try {
    (void)minder::server::load_config_file(path);
    FAIL() << "the file was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("not valid JSON"), std::string::npos) << e.what();
  }
}

TEST(Config, EveryReaderReadsExactlyItsSectionsSchemaKeys) {
  // Every optional part present, so every nested reader runs: a key read that the schema lacks,
  // or a schema key that no reader reads, throws ConfigError naming it.
  const json document = {{"devices", {{"ptz", json::object()}, {"laser", json::object()},
                                      {"motors", json::object()}, {"sonar", json::object()}}}};
  const auto c = minder::server::read_config(document);
  EXPECT_TRUE(c.devices.ptz && c.devices.laser && c.devices.motors && c.devices.sonar);
  EXPECT_FALSE(c.mqtt) << "mqtt.url defaults to null: no bridge";
  EXPECT_EQ(c.document["api"]["listen"], "127.0.0.1:8080") << "the document carries the schema defaults";
  EXPECT_EQ(c.tracking.detector.method, c.detector.method) << "the tracking stage detects with the detector section";
}

TEST(Config, ReadConfigNamesTheKeyOfABadValue) {
  EXPECT_EQ(error_key([] { (void)minder::server::read_config({{"tracker", {{"pf", {{"sigma", 0}}}}}}); }), "tracker.pf.sigma");
  EXPECT_EQ(error_key([] { (void)minder::server::read_config({{"control", {{"pd", {{"dead_band_deg", 5}, {"dead_band_exit_deg", 1}}}}}}); }),
            "control.pd.dead_band_exit_deg");
}
