// The api, stream, source, log_level and data_dir sections read into typed values like every
// other section: schema defaults, errors naming the key; and every section's typed difference
// for listeners.
#include "support/section_patches.hpp"

#include <minder/api/access.hpp>
#include <minder/server/config/config_schema.hpp>
#include <minder/server/config/config_store.hpp>
#include <minder/server/config_error.hpp>

#include <gtest/gtest.h>

#include <cstdlib>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>

namespace {

namespace ms = minder::server;
using nlohmann::json;

// "key: message" of the ConfigError `f` throws, or "<no error>".
std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const ms::ConfigError& e) {
    return e.what();
  }
  return "<no error>";
}

std::string key_of(const json& document) {
  try {
    (void)ms::read_config(document);
  } catch (const ms::ConfigError& e) {
    return e.key;
  }
  return "<no error>";
}

// Calls `f(name, &Config::member)` for every typed section of Config.
template <class F>
void for_each_typed_section(F&& f) {
  f("api", &ms::Config::api);
  f("attention", &ms::Config::attention);
  f("control", &ms::Config::control);
  f("data_dir", &ms::Config::data_dir);
  f("detector", &ms::Config::detector);
  f("devices", &ms::Config::devices);
  f("log_level", &ms::Config::log_level);
  f("mqtt", &ms::Config::mqtt);
  f("people", &ms::Config::people);
  f("recognition", &ms::Config::recognition);
  f("sim", &ms::Config::sim);
  f("source", &ms::Config::source);
  f("stream", &ms::Config::stream);
  f("tracking", &ms::Config::tracking);
}

// The typed section the schema's section `key` is read into (the "tracker" section into `tracking`).
std::string typed_section_of(const std::string& key) { return key == "tracker" ? "tracking" : key; }

// A Config of the value types' written-in defaults.
const ms::Config& written_in() {
  static const ms::Config config;
  return config;
}

// Per typed section: whether the value read from the schema's defaults equals the value type's
// written-in defaults (what code that builds the value without a config gets).
using DefaultsCheck = std::function<void(const ms::Config& read)>;

const std::map<std::string, DefaultsCheck>& defaults_checks() {
  static const auto checks = [] {
    std::map<std::string, DefaultsCheck> m;
    for_each_typed_section([&m](const char* name, auto section) {
      m.emplace(name, [section](const ms::Config& read) { EXPECT_EQ(read.*section, written_in().*section); });
    });
    return m;
  }();
  return checks;
}

TEST(ConfigSections, SchemaDefaultsEqualTheValueTypesDefaultsOfEverySection) {
  const ms::Config c = ms::read_config(json::object());
  for (const auto& [key, schema] : ms::config_schema()["properties"].items()) {
    SCOPED_TRACE(key);
    const auto check = defaults_checks().find(typed_section_of(key));
    ASSERT_NE(check, defaults_checks().end()) << "no defaults check for the schema's section " << key;
    check->second(c);
  }
}

// Spot checks against the schema's own numbers, so equal-but-wrong defaults on both sides fail.
TEST(ConfigSections, TheDefaultsAreTheSchemasNumbers) {
  const ms::Config c = ms::read_config(json::object());
  EXPECT_EQ(c.log_level, ms::LogLevel::info);
  EXPECT_FALSE(c.data_dir.has_value());
  EXPECT_FALSE(c.mqtt) << "no bridge by default";
  EXPECT_EQ(c.api.listen.address().to_string(), "127.0.0.1");
  EXPECT_EQ(c.api.listen.port(), 8080);
  EXPECT_EQ(c.api.policy.ws_idle_timeout, std::chrono::milliseconds(15000));
  EXPECT_EQ(c.api.policy.max_body_bytes, 8388608u);
  EXPECT_FALSE(c.api.token.has_value());
  EXPECT_FALSE(c.api.web_root.has_value());
  EXPECT_EQ(c.stream.jpeg_quality, 75);
  EXPECT_EQ(c.source.spec, "sim");
  EXPECT_TRUE(c.source.loop);
  EXPECT_TRUE(c.recognition.recognizer.normalize.align_eyes);
  EXPECT_EQ(c.recognition.recognizer.normalize.size, cv::Size(46, 56));
  EXPECT_EQ(c.recognition.stage.align_budget, 1);
  EXPECT_EQ(c.recognition.stage.align_interval, 5);
  EXPECT_EQ(c.recognition.stage.vote.window, 10);
  EXPECT_EQ(c.recognition.strangers.vote_window, 10);
  EXPECT_EQ(c.recognition.cohort_first, 100u);
  EXPECT_TRUE(c.attention.enabled);
  EXPECT_EQ(c.attention.stage.fit_budget, 1);
  EXPECT_EQ(c.attention.stage.fit_interval, 2);
  EXPECT_EQ(c.attention.landmarks.dlib_cascades, 10);
  EXPECT_DOUBLE_EQ(c.attention.stage.smoothing, 0.6);
  EXPECT_EQ(c.attention.stage.detect_every, 15);
  EXPECT_DOUBLE_EQ(c.control.obstacles.stop_m, 0.35);
  EXPECT_EQ(c.sim.scenario, "follow");
  EXPECT_DOUBLE_EQ(c.sim.camera.fps, 20.0);
}

TEST(ConfigSections, GivenValuesAreReadIntoTheTypedSections) {
  const ms::Config c = ms::read_config({{"api", {{"listen", "0.0.0.0:9000"}, {"token", "a-write-token"}, {"web_root", "/srv/web"},
                                                 {"io_threads", 3}, {"ws_idle_timeout_s", 2.5}, {"rate_limit_burst", 7},
                                                 {"cors_origins", {"http://a.example"}}, {"allowed_hosts", {"robot.local"}}}},
                                        {"stream", {{"max_frame_fps", 5}, {"jpeg_quality", 40}, {"max_frame_width", 320}}},
                                        {"source", {{"spec", "synthetic?fps=5"}, {"loop", false}}},
                                        {"log_level", "debug"},
                                        {"data_dir", "/var/lib/minder"}});
  EXPECT_EQ(c.api.listen.address().to_string(), "0.0.0.0");
  EXPECT_EQ(c.api.listen.port(), 9000);
  EXPECT_EQ(c.api.token, minder::api::hashed_token("a-write-token")) << "the typed value keeps the token hashed";
  EXPECT_EQ(c.api.web_root, std::filesystem::path("/srv/web"));
  EXPECT_EQ(c.api.io_threads, 3);
  EXPECT_EQ(c.api.policy.cors_origins, std::vector<std::string>{"http://a.example"});
  EXPECT_EQ(c.api.policy.allowed_hosts, std::vector<std::string>{"robot.local"});
  EXPECT_EQ(c.stream, (ms::StreamConfig{5.0, 40, 320}));
  EXPECT_EQ(c.source, (ms::SourceConfig{"synthetic?fps=5", false}));
  EXPECT_FALSE(ms::simulated(c.source));
  EXPECT_FALSE(ms::frame_source_spec(c.source).loop) << "source.loop applies when the spec does not say";
  EXPECT_TRUE(ms::frame_source_spec({"synthetic?loop=true", false}).loop) << "the spec's ?loop= wins";
  EXPECT_EQ(c.log_level, ms::LogLevel::debug);
  EXPECT_EQ(c.data_dir, std::filesystem::path("/var/lib/minder"));

  const auto policy = ms::policy_from(c.api, c.stream);
  EXPECT_EQ(policy.ws_idle_timeout, std::chrono::milliseconds(2500));
  EXPECT_DOUBLE_EQ(policy.rate_limit.burst, 7);
  EXPECT_DOUBLE_EQ(policy.max_frame_fps, 5);
  EXPECT_EQ(policy.allowed_hosts, c.api.policy.allowed_hosts);
}

TEST(ConfigSections, BadValuesAreRefusedNamingTheKey) {
  EXPECT_EQ(key_of({{"api", {{"io_threads", 17}}}}), "api.io_threads");
  EXPECT_EQ(key_of({{"api", {{"ws_idle_timeout_s", 0.5}}}}), "api.ws_idle_timeout_s");
  EXPECT_EQ(key_of({{"api", {{"listen", "127.0.0.1:99999"}}}}), "api.listen");
  EXPECT_EQ(key_of({{"api", {{"allowed_hosts", {"a/b"}}}}}), "api.allowed_hosts[0]");
  EXPECT_EQ(key_of({{"api", {{"token", "sha256:0123"}}}}), "api.token");
  EXPECT_EQ(key_of({{"api", {{"read_token", "a-read-token"}}}}), "api.read_token") << "a read token needs a write token";
  EXPECT_EQ(key_of({{"stream", {{"max_frame_fps", 0}}}}), "stream.max_frame_fps");
  EXPECT_EQ(key_of({{"stream", {{"jpeg_quality", 101}}}}), "stream.jpeg_quality");
  EXPECT_EQ(key_of({{"stream", {{"max_frame_width", 32}}}}), "stream.max_frame_width");
  EXPECT_EQ(key_of({{"source", {{"spec", "nonsense:x"}}}}), "source.spec");
  EXPECT_EQ(key_of({{"source", {{"loop", 1}}}}), "source.loop");
  EXPECT_EQ(key_of({{"log_level", "loud"}}), "log_level");
  EXPECT_EQ(key_of({{"data_dir", ""}}), "data_dir");
  // The typed readers' own messages read like the validator's, with the schema's bounds.
  EXPECT_EQ(error_of([] { (void)ms::parse_stream_config({{"jpeg_quality", 5}}); }),
            "stream.jpeg_quality: must be at least 10, got 5");
  EXPECT_EQ(error_of([] { (void)ms::parse_api_config({{"max_connections", 0}}); }),
            "api.max_connections: must be at least 1, got 0");
  EXPECT_EQ(error_of([] { (void)ms::parse_source_config({{"spek", "sim"}}); }), "source.spek: unknown key");
}

TEST(ConfigSections, ListeningBeyondLoopbackNeedsAWriteTokenFromTheConfigOrTheEnvironment) {
  // The environment as it was, put back when the test ends.
  struct RestoreToken {
    std::optional<std::string> was;
    ~RestoreToken() { was ? ::setenv("MINDER_TOKEN", was->c_str(), 1) : ::unsetenv("MINDER_TOKEN"); }
  } restore{std::getenv("MINDER_TOKEN") ? std::optional<std::string>(std::getenv("MINDER_TOKEN")) : std::nullopt};
  const json network = {{"api", {{"listen", "0.0.0.0:0"}}}};
  ::unsetenv("MINDER_TOKEN");
  EXPECT_EQ(key_of(network), "api.listen");
  ::setenv("MINDER_TOKEN", "an-environment-token", 1);
  EXPECT_EQ(key_of(network), "<no error>");
  const ms::Config c = ms::read_config(network);
  EXPECT_EQ(ms::effective_token(c.api), "an-environment-token");
  EXPECT_FALSE(c.api.token.has_value()) << "the environment's token is not the config's";
}

TEST(ConfigSections, AListenerSeesTheTypedDifferenceOfEachChangedSection) {
  ms::ConfigStore store({}, {}, std::nullopt);
  std::vector<ms::ConfigChange> changes;
  store.on_change([&](const ms::ConfigChange& change) { changes.push_back(change); });
  (void)store.patch({{"stream", {{"jpeg_quality", 60}}},
                     {"api", {{"listen", "127.0.0.1:0"}, {"token", "a-patched-token"}}},
                     {"log_level", "warn"}});
  ASSERT_EQ(changes.size(), 1u);
  const ms::ConfigChange& change = changes[0];
  const auto stream = change.of(&ms::Config::stream);
  ASSERT_TRUE(stream);
  EXPECT_EQ(stream->before.jpeg_quality, 75);
  EXPECT_EQ(stream->after.jpeg_quality, 60);
  EXPECT_EQ(stream->after.max_frame_width, stream->before.max_frame_width);
  const auto api = change.of(&ms::Config::api);
  ASSERT_TRUE(api);
  EXPECT_EQ(api->before.listen.port(), 8080);
  EXPECT_EQ(api->after.listen.port(), 0);
  EXPECT_EQ(api->after.token, minder::api::hashed_token("a-patched-token"));
  const auto level = change.of(&ms::Config::log_level);
  ASSERT_TRUE(level);
  EXPECT_EQ(level->after, ms::LogLevel::warn);
  EXPECT_FALSE(change.of(&ms::Config::source)) << "an unchanged section has no difference";
  EXPECT_FALSE(change.of(&ms::Config::data_dir));

  (void)store.patch({{"source", {{"spec", "synthetic"}}}});
  ASSERT_EQ(changes.size(), 2u);
  const auto source = changes[1].of(&ms::Config::source);
  ASSERT_TRUE(source);
  EXPECT_EQ(source->before.spec, "sim");
  EXPECT_EQ(source->after.spec, "synthetic");
  EXPECT_FALSE(changes[1].of(&ms::Config::stream));
  EXPECT_FALSE(changes[1].of(&ms::Config::api)) << "the hashed token reads the same again";
}

// Every typed section of Config by name, and whether a change reports its difference.
using Differs = std::function<bool(const ms::ConfigChange&)>;

const std::map<std::string, Differs>& typed_sections() {
  static const auto sections = [] {
    std::map<std::string, Differs> m;
    for_each_typed_section([&m](const char* name, auto section) {
      m.emplace(name, [section](const ms::ConfigChange& change) { return change.of(section).has_value(); });
    });
    return m;
  }();
  return sections;
}

// The typed sections a patch of the schema's section `key` changes: its own (the "tracker"
// section is read into `tracking`), and `tracking` for the detector too, whose parameters it holds.
std::set<std::string> expected_differences(const std::string& key) {
  if (key == "detector") return {"detector", "tracking"};
  return {typed_section_of(key)};
}

TEST(ConfigSections, EverySectionsTypedDifferenceIsReportedWhenAndOnlyWhenItChanged) {
  std::set<std::string> reported;
  for (const auto& [key, schema] : ms::config_schema()["properties"].items()) {
    SCOPED_TRACE(key);
    const auto patch = minder::test::section_patch(key);
    ASSERT_TRUE(patch) << "no patch for the schema's section " << key << " (tests/support/section_patches.hpp)";
    ms::ConfigStore store({}, {}, std::nullopt);
    std::vector<ms::ConfigChange> changes;
    store.on_change([&](const ms::ConfigChange& change) { changes.push_back(change); });
    (void)store.patch(*patch);
    ASSERT_EQ(changes.size(), 1u);
    std::set<std::string> differ;
    for (const auto& [name, differs_in] : typed_sections())
      if (differs_in(changes[0])) differ.insert(name);
    EXPECT_EQ(differ, expected_differences(key));
    reported.insert(differ.begin(), differ.end());
    // The same patch again changes nothing: no listener call, so no difference either.
    (void)store.patch(*patch);
    EXPECT_EQ(changes.size(), 1u);
  }
  for (const auto& [name, differs_in] : typed_sections())
    EXPECT_TRUE(reported.count(name)) << "no section's change reports the typed section " << name;
}

TEST(ConfigSections, ATypedDifferenceCarriesTheSectionsValuesBeforeAndAfter) {
  ms::ConfigStore store({}, {}, std::nullopt);
  std::vector<ms::ConfigChange> changes;
  store.on_change([&](const ms::ConfigChange& change) { changes.push_back(change); });
  (void)store.patch({{"control", {{"stall_timeout_ms", 450}}},
                     {"devices", {{"motors", {{"driver", "sim"}}}}},
                     {"mqtt", {{"url", "mqtt://127.0.0.1:1883"}, {"prefix", "robots"}}}});
  ASSERT_EQ(changes.size(), 1u);
  const auto control = changes[0].of(&ms::Config::control);
  ASSERT_TRUE(control);
  EXPECT_EQ(control->before.stall_timeout, std::chrono::milliseconds(300));
  EXPECT_EQ(control->after.stall_timeout, std::chrono::milliseconds(450));
  const auto devices = changes[0].of(&ms::Config::devices);
  ASSERT_TRUE(devices);
  EXPECT_FALSE(devices->before.motors);
  ASSERT_TRUE(devices->after.motors);
  EXPECT_EQ(devices->after.motors->driver, "sim");
  const auto mqtt = changes[0].of(&ms::Config::mqtt);
  ASSERT_TRUE(mqtt);
  EXPECT_FALSE(mqtt->before) << "no bridge while mqtt.url is null";
  ASSERT_TRUE(mqtt->after);
  EXPECT_EQ(mqtt->after->prefix, "robots");
  EXPECT_EQ(mqtt->after->client.broker.port, 1883);

  // A key whose section is not read while another key says so changes the document, not the value.
  (void)store.patch({{"mqtt", {{"url", nullptr}}}});
  ASSERT_EQ(changes.size(), 2u);
  (void)store.patch({{"mqtt", {{"prefix", "others"}}}});
  ASSERT_EQ(changes.size(), 3u) << "the document changed";
  EXPECT_FALSE(changes[2].of(&ms::Config::mqtt)) << "with no broker there is no bridge either way";
}

}  // namespace
