// The bridge against a real mosquitto broker: retained availability, state and discovery as a
// newly arriving client reads them, events passed on as is, a removed person's entity cleared,
// commands with and without permission, reconnect and re-publish after a broker restart, and
// the bounded offline queue.
#include "support/mosquitto_broker.hpp"
#include "support/mqtt_probe.hpp"

#include <minder/mqtt/bridge.hpp>

#include <gtest/gtest.h>

#include <atomic>
#include <mutex>

namespace {

using minder::mqtt::Bridge;
using minder::mqtt::BridgeParams;
using minder::mqtt::Person;
using minder::test::MosquittoBroker;
using minder::test::MqttProbe;
using minder::test::MqttRecord;
using nlohmann::json;
using namespace std::chrono_literals;

struct Fixture {
  std::mutex mu;
  std::vector<Person> people{{5, "Ann", "master"}};
  std::vector<std::string> estops, modes;

  minder::mqtt::BridgeHooks hooks() {
    minder::mqtt::BridgeHooks h;
    h.commands.e_stop = [this](const std::string& r) -> minder::mqtt::CommandOutcome {
      std::lock_guard lock(mu);
      estops.push_back(r);
      return std::nullopt;
    };
    h.commands.set_mode = [this](const std::string& m) -> minder::mqtt::CommandOutcome {
      std::lock_guard lock(mu);
      modes.push_back(m);
      return std::nullopt;
    };
    h.commands.follow = [](std::optional<int>) -> minder::mqtt::CommandOutcome { return std::nullopt; };
    h.people = [this]() -> std::optional<std::vector<Person>> {
      std::lock_guard lock(mu);
      return people;
    };
    h.version = "test";
    return h;
  }
};

BridgeParams params(const MosquittoBroker& broker, const std::string& robot) {
  BridgeParams p;
  p.robot_id = robot;
  p.client.broker = {false, "127.0.0.1", broker.port()};
  p.client.reconnect_min = 50ms;
  p.client.reconnect_max = 200ms;
  return p;
}

// A started bridge with the recorded hooks of its own Fixture.
struct Bridged {
  explicit Bridged(BridgeParams p) : bridge(std::move(p), f.hooks()) { bridge.start(); }
  Fixture f;
  Bridge bridge;
};

std::shared_ptr<const std::string> text(const json& j) { return std::make_shared<const std::string>(j.dump()); }

json tracks_with_ann() {
  return {{"type", "tracks"}, {"seq", 1}, {"t", 0.1},
          {"tracks", {{{"id", 3}, {"state", "confirmed"}, {"identity", {{"person_id", 5}, {"name", "Ann"}, {"role", "master"}}}}}}};
}

auto payload_is(const std::string& topic, const std::function<bool(const json&)>& pred) {
  return [topic, pred](const MqttRecord& r) {
    if (r.topic != topic) return false;
    const json j = json::parse(r.payload, nullptr, false);
    return !j.is_discarded() && pred(j);
  };
}

TEST(MqttBridge, RetainedStateAndDiscoveryReachALateSubscriberAndEventsPassAsIs) {
  MINDER_SKIP_WITHOUT_MOSQUITTO();
  MosquittoBroker broker;
  Bridged b(params(broker, "r1"));
  auto& bridge = b.bridge;
  bridge.on_stream("tracks", text(tracks_with_ann()));
  bridge.on_stream("frames", text({{"type", "frame"}}));  // not a bridge topic
  {
    MqttProbe wait(broker.port(), "minder/r1/state");
    ASSERT_TRUE(wait.wait_for(payload_is("minder/r1/state", [](const json& j) { return j["master_present"] == true; })));
  }
  MqttProbe late(broker.port(), "minder/r1/#");
  const auto online = late.wait_topic("minder/r1/availability");
  ASSERT_TRUE(online);
  EXPECT_EQ(online->payload, "online");
  EXPECT_TRUE(online->retained);
  const auto state = late.wait_topic("minder/r1/state");
  ASSERT_TRUE(state);
  EXPECT_TRUE(state->retained);
  const json s = json::parse(state->payload);
  EXPECT_EQ(s["in_view"][0]["person_id"], 5);
  EXPECT_EQ(s["in_view"][0]["name"], "Ann");
  const auto ann = late.wait_topic("minder/r1/people/5");
  ASSERT_TRUE(ann);
  EXPECT_EQ(json::parse(ann->payload)["state"], "home");

  MqttProbe ha(broker.port(), "homeassistant/#");
  for (const char* topic : {"homeassistant/binary_sensor/minder_r1/master_present/config",
                            "homeassistant/sensor/minder_r1/control_state/config", "homeassistant/button/minder_r1/estop/config",
                            "homeassistant/sensor/minder_r1/person_5/config"}) {
    const auto c = ha.wait_topic(topic);
    ASSERT_TRUE(c) << topic;
    EXPECT_TRUE(c->retained);
    EXPECT_EQ(json::parse(c->payload)["device"]["identifiers"][0], "minder_r1");
  }

  const json event = {{"type", "event"}, {"seq", 9}, {"t", 0.3}, {"kind", "master_present"}, {"track_id", 3},
                      {"person_id", 5}, {"name", "Ann"}, {"event_id", 12}};
  bridge.on_stream("events", text(event));
  const auto e = late.wait_topic("minder/r1/events");
  ASSERT_TRUE(e);
  EXPECT_FALSE(e->retained);
  EXPECT_EQ(json::parse(e->payload), event);
  EXPECT_FALSE(late.wait_topic("minder/r1/tracks", 300ms)) << "tracks are off by default";
}

TEST(MqttBridge, TracksArePublishedOnlyWhenAskedAndAtTheCappedRate) {
  MINDER_SKIP_WITHOUT_MOSQUITTO();
  MosquittoBroker broker;
  auto p = params(broker, "tr");
  p.topics.tracks = true;
  p.tracks_max_hz = 1;
  Bridged b(std::move(p));
  auto& bridge = b.bridge;
  MqttProbe probe(broker.port(), "minder/tr/#");
  ASSERT_TRUE(probe.wait_payload("minder/tr/availability", "online"));
  constexpr int kBurst = 50;  // sent back to back: far less than a second
  for (int i = 1; i <= kBurst; ++i) {
    json m = tracks_with_ann();
    m["seq"] = i;
    bridge.on_stream("tracks", text(m));
  }
  const auto first = probe.wait_topic("minder/tr/tracks");
  ASSERT_TRUE(first);
  EXPECT_EQ(json::parse(first->payload)["seq"], 1);
  std::this_thread::sleep_for(500ms);  // let anything else that was sent arrive
  int received = 0;
  for (const auto& r : probe.records()) received += r.topic == "minder/tr/tracks";
  EXPECT_LT(received, 5) << "the burst was not capped";
}

TEST(MqttBridge, ConnectsOverTlsCheckingTheBrokersCertificate) {
  if (!MosquittoBroker::tls_available()) GTEST_SKIP() << "mosquitto or openssl is not installed";
  MosquittoBroker broker(MosquittoBroker::Listeners::plain_and_tls);
  MqttProbe plain(broker.port(), "minder/#");
  for (const bool trusted : {true, false}) {
    auto p = params(broker, trusted ? "tls" : "untrusted");
    p.client.broker = {true, "127.0.0.1", broker.tls_port()};
    if (trusted) p.client.tls.ca_file = broker.ca_file();  // else the system's CAs, which never signed it
    Bridged b(std::move(p));
    auto& bridge = b.bridge;
    const auto online = plain.wait_payload(trusted ? "minder/tls/availability" : "minder/untrusted/availability", "online",
                                           trusted ? 10s : 1500ms);
    EXPECT_EQ(online.has_value(), trusted);
    EXPECT_EQ(bridge.counters().client.connected, trusted);
  }
}

TEST(MqttBridge, AnUnenrolledPersonLosesTheirEntity) {
  MINDER_SKIP_WITHOUT_MOSQUITTO();
  MosquittoBroker broker;
  Bridged b(params(broker, "r2"));
  MqttProbe ha(broker.port(), "homeassistant/sensor/minder_r2/person_5/config");
  ASSERT_TRUE(ha.wait_for([](const MqttRecord& r) { return !r.payload.empty(); }));
  {
    std::lock_guard lock(b.f.mu);
    b.f.people.clear();
  }
  ASSERT_TRUE(ha.wait_for([](const MqttRecord& r) { return r.payload.empty(); }));
  MqttProbe late(broker.port(), "homeassistant/#");
  EXPECT_FALSE(late.wait_topic("homeassistant/sensor/minder_r2/person_5/config", 500ms)) << "the empty config is retained";
}

TEST(MqttBridge, CommandsNeedPermissionButTheEStopAlwaysWorks) {
  MINDER_SKIP_WITHOUT_MOSQUITTO();
  MosquittoBroker broker;
  for (const bool allowed : {false, true}) {
    auto p = params(broker, allowed ? "open" : "closed");
    p.commands = allowed;
    Bridged b(std::move(p));
    const std::string base = std::string("minder/") + (allowed ? "open" : "closed");
    MqttProbe probe(broker.port(), base + "/#");
    ASSERT_TRUE(probe.wait_topic(base + "/availability"));  // the bridge is connected and subscribed
    probe.publish(base + "/cmd/mode", R"({"mode":"manual","id":"m1"})");
    const auto mode = probe.wait_topic(base + "/reply/mode");
    ASSERT_TRUE(mode);
    const json m = json::parse(mode->payload);
    EXPECT_EQ(m["id"], "m1");
    EXPECT_EQ(m["ok"], allowed);
    if (!allowed) {
      EXPECT_EQ(m["error"]["code"], "forbidden");
    }
    probe.publish(base + "/cmd/estop", "{}");
    const auto stop = probe.wait_topic(base + "/reply/estop");
    ASSERT_TRUE(stop);
    EXPECT_TRUE(json::parse(stop->payload)["ok"]);
    std::lock_guard lock(b.f.mu);
    EXPECT_EQ(b.f.estops.size(), 1u);
    EXPECT_EQ(b.f.modes.size(), allowed ? 1u : 0u);
  }
}

TEST(MqttBridge, ReconnectsAfterABrokerRestartAndPublishesItsRetainedStateAgain) {
  MINDER_SKIP_WITHOUT_MOSQUITTO();
  MosquittoBroker broker;
  Bridged b(params(broker, "r3"));
  auto& bridge = b.bridge;
  bridge.on_stream("tracks", text(tracks_with_ann()));
  {
    MqttProbe probe(broker.port(), "minder/r3/state");
    ASSERT_TRUE(probe.wait_topic("minder/r3/state"));
  }
  const auto connects = bridge.counters().client.connects;
  broker.restart();  // no persistence: every retained message is gone
  MqttProbe after(broker.port(), "#");
  const auto online = after.wait_for([](const MqttRecord& r) { return r.topic == "minder/r3/availability" && r.payload == "online"; });
  ASSERT_TRUE(online) << "no reconnect";
  ASSERT_TRUE(after.wait_for(payload_is("minder/r3/state", [](const json& j) { return j["master_present"] == true; })));
  ASSERT_TRUE(after.wait_topic("homeassistant/sensor/minder_r3/person_5/config"));
  ASSERT_TRUE(after.wait_topic("minder/r3/people/5"));
  EXPECT_GT(bridge.counters().client.connects, connects);
  EXPECT_TRUE(bridge.counters().client.connected);
}

TEST(MqttBridge, WhileTheBrokerIsAwayTheQueueIsBoundedAndDropsAreCounted) {
  MINDER_SKIP_WITHOUT_MOSQUITTO();
  MosquittoBroker broker;
  broker.kill();
  auto p = params(broker, "r4");
  p.client.queue_limit = 10;
  Bridged b(std::move(p));
  auto& bridge = b.bridge;
  for (int i = 1; i <= 100; ++i) bridge.on_stream("events", text({{"type", "event"}, {"kind", "identity"}, {"event_id", i}}));
  const auto end = std::chrono::steady_clock::now() + 10s;
  while (bridge.counters().client.dropped < 90 && std::chrono::steady_clock::now() < end) std::this_thread::sleep_for(20ms);
  const auto c = bridge.counters();
  EXPECT_GE(c.client.dropped, 90u);
  EXPECT_LE(c.client.queued, 10u);
  EXPECT_FALSE(c.client.connected);
}

TEST(MqttBridge, AStalledBrokerFillsOnlyTheBoundedQueueAndTheNewestArriveWhenItResumes) {
  MINDER_SKIP_WITHOUT_MOSQUITTO();
  MosquittoBroker broker;
  auto p = params(broker, "r5");
  p.client.queue_limit = 10;
  p.topics.discovery = false;
  Bridged b(std::move(p));
  auto& bridge = b.bridge;
  MqttProbe probe(broker.port(), "minder/r5/events");
  MqttProbe online(broker.port(), "minder/r5/availability");
  ASSERT_TRUE(online.wait_topic("minder/r5/availability"));
  broker.pause();
  constexpr int kEvents = 200;
  for (int i = 1; i <= kEvents; ++i) bridge.on_stream("events", text({{"type", "event"}, {"kind", "identity"}, {"event_id", i}}));
  // Unacknowledged QoS 1 messages stop at Client::kMaxInFlight, the rest wait in the queue.
  const auto at_least = static_cast<std::uint64_t>(kEvents - minder::mqtt::Client::kMaxInFlight - 10);
  const auto end = std::chrono::steady_clock::now() + 10s;
  while (bridge.counters().client.dropped < at_least && std::chrono::steady_clock::now() < end) std::this_thread::sleep_for(20ms);
  EXPECT_GE(bridge.counters().client.dropped, at_least);
  EXPECT_LE(bridge.counters().client.queued, 10u);
  broker.resume();
  ASSERT_TRUE(probe.wait_for(payload_is("minder/r5/events", [](const json& j) { return j["event_id"] == kEvents; })))
      << "the newest event was kept and sent once the broker read again";
}

}  // namespace
