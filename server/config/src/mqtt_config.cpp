#include <minder/server/config/mqtt_config.hpp>

#include <minder/server/config/section_reader.hpp>

#include <unistd.h>

#include <climits>
#include <fstream>

namespace minder::server {
namespace {

std::string host_name() {
  char buf[HOST_NAME_MAX + 1] = {};
  if (::gethostname(buf, sizeof buf - 1) != 0 || !*buf) return "minder";
  std::string name = buf;
  // A topic level must not hold MQTT's separators and wildcards.
  for (char& c : name)
    if (c == '/' || c == '+' || c == '#') c = '_';
  return name;
}

}  // namespace

std::optional<mqtt::BridgeParams> parse_mqtt_config(const nlohmann::json& section) {
  mqtt::BridgeParams p;
  auto& c = p.client;
  std::string url, robot_id, username, password, ca, cert, key;
  SectionReader r(section, "mqtt");
  r.nullable_string("url", url);
  r.nullable_string("robot_id", robot_id);
  r.string("prefix", p.prefix);
  r.boolean("commands", p.commands);
  r.nullable_string("username", username);
  if (const auto* pw = r.find("password"); pw && !pw->is_null()) {
    if (!pw->is_string()) r.fail("password", "must be a string or null");
    password = pw->get<std::string>();
    if (username.empty()) r.fail("password", "needs mqtt.username");
    c.password = password;
  }
  r.section("tls", [&](SectionReader& t) {
    t.nullable_string("ca_file", ca);
    t.nullable_string("cert_file", cert);
    t.nullable_string("key_file", key);
  });
  r.integer("qos", p.qos);
  r.section("topics", [&](SectionReader& t) {
    t.boolean("events", p.topics.events);
    t.boolean("state", p.topics.state);
    t.boolean("tracks", p.topics.tracks);
    t.boolean("discovery", p.topics.discovery);
  });
  r.number("tracks_max_hz", p.tracks_max_hz);
  r.number("away_after_s", p.away_after_s);
  r.string("discovery_prefix", p.discovery_prefix);
  r.integer("queue_limit", c.queue_limit);
  r.integer("keepalive_s", c.keepalive_s);
  r.finish();
  if (url.empty()) return std::nullopt;
  const auto broker = mqtt::parse_broker_url(url);
  if (!broker) r.fail("url", "must be mqtt://HOST[:PORT] or mqtts://HOST[:PORT], got \"" + url + "\"");
  c.broker = *broker;
  if (!c.broker.tls && (!ca.empty() || !cert.empty() || !key.empty()))
    throw ConfigError("mqtt.tls", "TLS files need an mqtts:// url");
  if (cert.empty() != key.empty()) throw ConfigError(cert.empty() ? "mqtt.tls.cert_file" : "mqtt.tls.key_file",
                                                     "a client certificate needs both cert_file and key_file");
  for (const auto& [name, file] : {std::pair{"ca_file", &ca}, {"cert_file", &cert}, {"key_file", &key}})
    if (!file->empty() && !std::ifstream(*file))
      throw ConfigError(std::string("mqtt.tls.") + name, "cannot read \"" + *file + "\"");
  if (!username.empty()) c.username = username;
  c.tls = {ca, cert, key};
  p.robot_id = robot_id.empty() ? host_name() : robot_id;
  if (p.prefix.find_first_of("+#") != std::string::npos || p.prefix.front() == '/' || p.prefix.back() == '/')
    r.fail("prefix", "must be topic levels without wildcards or a leading or trailing '/'");
  if (p.robot_id.find_first_of("/+#") != std::string::npos) r.fail("robot_id", "must be one topic level");
  return p;
}

}  // namespace minder::server
