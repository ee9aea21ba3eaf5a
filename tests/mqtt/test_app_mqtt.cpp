// minderd (the App) with mqtt.url set: the e-stop over MQTT stops the robot with mqtt.commands
// off while the mode command is refused, the events on MQTT are the very messages of
// GET /api/v1/events, the state is retained, /metrics reports the bridge, and the broker
// password is not shown by GET /api/v1/config.
#include "support/app_fixture.hpp"
#include "support/http_client.hpp"
#include "support/mosquitto_broker.hpp"
#include "support/mqtt_probe.hpp"

#include <gtest/gtest.h>

namespace {

using minder::test::HttpClient;
using minder::test::MosquittoBroker;
using minder::test::MqttProbe;
using minder::test::MqttRecord;
using minder::test::RunningApp;
using nlohmann::json;
using namespace std::chrono_literals;

// A broker, the App on simulated devices bridged to it, and a client that has seen it online.
struct BridgedApp {
  explicit BridgedApp(bool commands)
      : app(json{{"devices", {{"ptz", {{"driver", "sim"}}}, {"motors", {{"driver", "sim"}}}}},
                 {"mqtt", {{"url", broker.url()}, {"robot_id", "app"}, {"commands", commands}}}}),
        probe(broker.port(), "minder/app/#") {
    online = probe.wait_payload("minder/app/availability", "online").has_value();
  }
  MosquittoBroker broker;
  RunningApp app;
  MqttProbe probe;
  bool online = false;
};

TEST(AppMqtt, EStopAlwaysWorksAndOtherCommandsNeedPermission) {
  MINDER_SKIP_WITHOUT_MOSQUITTO();
  BridgedApp b(false);
  ASSERT_TRUE(b.online);
  auto& probe = b.probe;
  HttpClient c(b.app.port());

  probe.publish("minder/app/cmd/mode", "manual");
  const auto refused = probe.wait_topic("minder/app/reply/mode");
  ASSERT_TRUE(refused);
  EXPECT_EQ(json::parse(refused->payload)["error"]["code"], "forbidden");
  EXPECT_EQ(c.get("/api/v1/control").json()["mode"], "auto");

  const auto before = probe.size();
  probe.publish("minder/app/cmd/estop", R"({"reason":"test"})");
  const auto stopped = probe.wait_topic("minder/app/reply/estop");
  ASSERT_TRUE(stopped);
  EXPECT_TRUE(json::parse(stopped->payload)["ok"]) << stopped->payload;
  EXPECT_EQ(c.get("/api/v1/control").json()["mode"], "stopped");

  // The control change is one event, the same on MQTT and on GET /api/v1/events.
  const auto event = probe.wait_for(
      [](const MqttRecord& r) {
        if (r.topic != "minder/app/events") return false;
        const json j = json::parse(r.payload);
        return j["kind"] == "control" && j["mode"] == "stopped";
      },
      10s, before);
  ASSERT_TRUE(event);
  const json e = json::parse(event->payload);
  const json logged = c.get("/api/v1/events?since=0").json();
  bool found = false;
  for (const auto& l : logged["events"]) found = found || l == e;
  EXPECT_TRUE(found) << e.dump() << " not in " << logged.dump();
  EXPECT_NE(e["reason"].get<std::string>().find("test"), std::string::npos);
  const auto state = probe.wait_for(
      [](const MqttRecord& r) { return r.topic == "minder/app/state" && json::parse(r.payload)["mode"] == "stopped"; }, 10s);
  ASSERT_TRUE(state);
  EXPECT_EQ(json::parse(state->payload)["control_state"], "idle");

  const std::string metrics = c.get("/metrics").body;
  EXPECT_NE(metrics.find("minder_mqtt_connected 1"), std::string::npos);
  EXPECT_NE(metrics.find("minder_mqtt_dropped_messages_total 0"), std::string::npos);
}

TEST(AppMqtt, ModeCommandWithPermission) {
  MINDER_SKIP_WITHOUT_MOSQUITTO();
  BridgedApp b(true);
  ASSERT_TRUE(b.online);
  auto& probe = b.probe;
  probe.publish("minder/app/cmd/mode", R"({"mode":"manual"})");
  const auto reply = probe.wait_topic("minder/app/reply/mode");
  ASSERT_TRUE(reply);
  EXPECT_TRUE(json::parse(reply->payload)["ok"]) << reply->payload;
  EXPECT_EQ(HttpClient(b.app.port()).get("/api/v1/control").json()["mode"], "manual");
  probe.publish("minder/app/cmd/follow", R"({"track_id": 999})");
  const auto follow = probe.wait_topic("minder/app/reply/follow");
  ASSERT_TRUE(follow);
  EXPECT_EQ(json::parse(follow->payload)["error"]["code"], "not_found");
}

TEST(AppMqtt, AConfigPatchStartsAndStopsTheBridge) {
  MINDER_SKIP_WITHOUT_MOSQUITTO();
  MosquittoBroker broker;
  RunningApp app;
  MqttProbe probe(broker.port(), "minder/patched/#");
  HttpClient c(app.port());
  const auto on = c.patch_json("/api/v1/config", {{"mqtt", {{"url", broker.url()}, {"robot_id", "patched"}}}});
  ASSERT_EQ(on.status, 200u) << on.body;
  ASSERT_TRUE(probe.wait_payload("minder/patched/availability", "online"));
  const auto bad = c.patch_json("/api/v1/config", {{"mqtt", {{"url", "mqtt://host:0"}}}});
  EXPECT_EQ(bad.status, 400u);
  EXPECT_EQ(bad.json()["error"]["field"], "mqtt.url");
  const auto seen = probe.size();
  ASSERT_EQ(c.patch_json("/api/v1/config", {{"mqtt", {{"url", nullptr}}}}).status, 200u);
  EXPECT_TRUE(probe.wait_payload("minder/patched/availability", "offline", 10s, seen));
}

TEST(AppMqtt, WithoutABrokerTheServerServesAndCountsWhatItCouldNotSend) {
  MINDER_SKIP_WITHOUT_MOSQUITTO();
  MosquittoBroker broker;
  broker.kill();  // a port where nobody listens
  RunningApp app(json{{"mqtt", {{"url", broker.url()}, {"robot_id", "alone"}, {"queue_limit", 10}, {"username", "robot"},
                                 {"password", "hunter22"}, {"topics", {{"tracks", true}}}, {"tracks_max_hz", 30}}}});
  HttpClient c(app.port());
  EXPECT_EQ(c.get("/api/v1/health").json()["status"], "ok");
  const auto cfg = c.get("/api/v1/config");
  EXPECT_EQ(cfg.json()["mqtt"]["password"], "***");
  EXPECT_EQ(cfg.body.find("hunter22"), std::string::npos);
  // Tracks at up to 30 a second overflow the 10-message queue: drops are counted, frames flow on.
  const auto dropped = [&] {
    const std::string m = c.get("/metrics").body;
    const auto at = m.find("\nminder_mqtt_dropped_messages_total ");
    return at == std::string::npos ? -1.0 : std::stod(m.substr(at + 36));
  };
  const auto end = std::chrono::steady_clock::now() + 20s;
  while (dropped() <= 0 && std::chrono::steady_clock::now() < end) std::this_thread::sleep_for(100ms);
  EXPECT_GT(dropped(), 0);
  EXPECT_NE(c.get("/metrics").body.find("\nminder_mqtt_connected 0"), std::string::npos);
  const auto processed = c.get("/api/v1/status").json()["frames"]["processed"].get<std::uint64_t>();
  const auto later = std::chrono::steady_clock::now() + 10s;
  while (c.get("/api/v1/status").json()["frames"]["processed"].get<std::uint64_t>() == processed &&
         std::chrono::steady_clock::now() < later)
    std::this_thread::sleep_for(50ms);
  EXPECT_GT(c.get("/api/v1/status").json()["frames"]["processed"].get<std::uint64_t>(), processed);
}

}  // namespace
