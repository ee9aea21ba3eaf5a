// The "mqtt" config section: off by default, defaults from the schema, and errors that name the key.
#include <minder/server/config/mqtt_config.hpp>
#include <minder/server/config/schema.hpp>
#include <minder/server/config_error.hpp>

#include <gtest/gtest.h>

#include <unistd.h>

namespace {

using minder::server::ConfigError;
using minder::server::parse_mqtt_config;
using nlohmann::json;

json section(const json& patch) {
  json c = minder::server::with_defaults(minder::server::config_schema(), json{{"mqtt", patch}});
  minder::server::validate(minder::server::config_schema(), c);
  return c["mqtt"];
}

std::string key_of(const json& patch) {
  try {
    (void)parse_mqtt_config(section(patch));
  } catch (const ConfigError& e) {
    return e.key;
  }
  return "";
}

TEST(MqttConfig, OffUnlessAUrlIsGiven) { EXPECT_FALSE(parse_mqtt_config(section(json::object()))); }

TEST(MqttConfig, DefaultsAndTheHostNameAsRobotId) {
  const auto p = parse_mqtt_config(section({{"url", "mqtt://127.0.0.1:1884"}}));
  ASSERT_TRUE(p);
  char host[256] = {};
  ASSERT_EQ(::gethostname(host, sizeof host - 1), 0);
  EXPECT_EQ(p->robot_id, host);
  EXPECT_EQ(p->prefix, "minder");
  EXPECT_FALSE(p->commands);
  EXPECT_EQ(p->qos, 1);
  EXPECT_TRUE(p->topics.events && p->topics.state && p->topics.discovery);
  EXPECT_FALSE(p->topics.tracks);
  EXPECT_EQ(p->client.broker.host, "127.0.0.1");
  EXPECT_EQ(p->client.broker.port, 1884);
  EXPECT_FALSE(p->client.username);
}

TEST(MqttConfig, ReadsEveryKey) {
  const auto p = parse_mqtt_config(section({{"url", "mqtts://broker:8884"}, {"robot_id", "hall-bot"}, {"prefix", "home/robots"},
                                            {"commands", true}, {"username", "minder"}, {"password", "secret"},
                                            {"qos", 0}, {"topics", {{"tracks", true}, {"discovery", false}}},
                                            {"tracks_max_hz", 5}, {"away_after_s", 60}, {"queue_limit", 50}}));
  ASSERT_TRUE(p);
  EXPECT_TRUE(p->client.broker.tls);
  EXPECT_EQ(p->robot_id, "hall-bot");
  EXPECT_EQ(p->prefix, "home/robots");
  EXPECT_TRUE(p->commands);
  EXPECT_EQ(p->client.username, "minder");
  EXPECT_EQ(p->client.password, "secret");
  EXPECT_EQ(p->qos, 0);
  EXPECT_TRUE(p->topics.tracks);
  EXPECT_FALSE(p->topics.discovery);
  EXPECT_EQ(p->tracks_max_hz, 5);
  EXPECT_EQ(p->away_after_s, 60);
  EXPECT_EQ(p->client.queue_limit, 50u);
}

TEST(MqttConfig, ErrorsNameTheKey) {
  EXPECT_EQ(key_of({{"url", "mqtt://host:99999"}}), "mqtt.url");
  EXPECT_EQ(key_of({{"url", "mqtt://h"}, {"password", "x"}}), "mqtt.password");
  EXPECT_EQ(key_of({{"url", "mqtt://h"}, {"tls", {{"ca_file", "/etc/hostname"}}}}), "mqtt.tls");
  EXPECT_EQ(key_of({{"url", "mqtts://h"}, {"tls", {{"cert_file", "/etc/hostname"}}}}), "mqtt.tls.key_file");
  EXPECT_EQ(key_of({{"url", "mqtts://h"}, {"tls", {{"ca_file", "/nonexistent/ca.pem"}}}}), "mqtt.tls.ca_file");
  EXPECT_THROW(section({{"robot_id", "a/b"}}), ConfigError);
  EXPECT_THROW(section({{"prefix", "minder/#"}}), ConfigError);
  EXPECT_THROW(section({{"qos", 3}}), ConfigError);
  EXPECT_THROW(section({{"url", "http://h"}}), ConfigError);
}

}  // namespace
