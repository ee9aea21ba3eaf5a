// The bridge's pure parts: command replies and permissions, presence state from stream
// messages, Home Assistant discovery configs, and the server's scene events.
#include <minder/mqtt/commands.hpp>
#include <minder/mqtt/discovery.hpp>
#include <minder/mqtt/presence.hpp>
#include <minder/server/scene_events.hpp>

#include <gtest/gtest.h>

namespace {

using namespace minder::mqtt;
using nlohmann::json;

BridgeParams params() {
  BridgeParams p;
  p.robot_id = "hall.bot";
  return p;
}

struct Recorder {
  std::vector<std::string> calls;
  CommandHooks hooks() {
    return {[this](const std::string& r) -> CommandOutcome { calls.push_back("estop:" + r); return std::nullopt; },
            [this](const std::string& m) -> CommandOutcome {
              calls.push_back("mode:" + m);
              if (m != "auto" && m != "manual" && m != "stopped") return CommandError{"bad_mode", "no"};
              return std::nullopt;
            },
            [this](std::optional<int> t) -> CommandOutcome {
              calls.push_back("follow:" + (t ? std::to_string(*t) : std::string("master")));
              return std::nullopt;
            }};
  }
};

TEST(MqttCommands, EStopIsAcceptedEvenWithCommandsOff) {
  const Topics t(params());
  Recorder r;
  const auto reply = handle_command(t, "minder/hall.bot/cmd/estop", R"({"reason":"door","id":7})", false, r.hooks(), 1);
  ASSERT_TRUE(reply);
  EXPECT_EQ(reply->topic, "minder/hall.bot/reply/estop");
  const json j = json::parse(reply->payload);
  EXPECT_TRUE(j["ok"]);
  EXPECT_EQ(j["id"], 7);
  ASSERT_EQ(r.calls.size(), 1u);
  EXPECT_EQ(r.calls[0], "estop:e-stop (mqtt): door");
  // Not JSON at all still stops the robot.
  EXPECT_TRUE(json::parse(handle_command(t, "minder/hall.bot/cmd/estop", "STOP", false, r.hooks(), 1)->payload)["ok"]);
  EXPECT_EQ(r.calls.size(), 2u);
}

TEST(MqttCommands, OtherCommandsNeedPermission) {
  const Topics t(params());
  Recorder r;
  const json denied = json::parse(handle_command(t, "minder/hall.bot/cmd/mode", "manual", false, r.hooks(), 1)->payload);
  EXPECT_FALSE(denied["ok"]);
  EXPECT_EQ(denied["error"]["code"], "forbidden");
  EXPECT_TRUE(r.calls.empty());

  EXPECT_TRUE(json::parse(handle_command(t, "minder/hall.bot/cmd/mode", "manual", true, r.hooks(), 1)->payload)["ok"]);
  EXPECT_TRUE(json::parse(handle_command(t, "minder/hall.bot/cmd/mode", R"({"mode":"auto"})", true, r.hooks(), 1)->payload)["ok"]);
  EXPECT_EQ(json::parse(handle_command(t, "minder/hall.bot/cmd/mode", "dance", true, r.hooks(), 1)->payload)["error"]["code"],
            "bad_mode");
  EXPECT_TRUE(json::parse(handle_command(t, "minder/hall.bot/cmd/follow", R"({"track_id":4})", true, r.hooks(), 1)->payload)["ok"]);
  EXPECT_TRUE(json::parse(handle_command(t, "minder/hall.bot/cmd/follow", R"({"track_id":null})", true, r.hooks(), 1)->payload)["ok"]);
  EXPECT_EQ(json::parse(handle_command(t, "minder/hall.bot/cmd/follow", "soon", true, r.hooks(), 1)->payload)["error"]["code"],
            "bad_payload");
  EXPECT_EQ(json::parse(handle_command(t, "minder/hall.bot/cmd/dance", "{}", true, r.hooks(), 1)->payload)["error"]["code"],
            "unknown_command");
  EXPECT_EQ(r.calls, (std::vector<std::string>{"mode:manual", "mode:auto", "mode:dance", "follow:4", "follow:master"}));
  EXPECT_FALSE(handle_command(t, "minder/hall.bot/reply/mode", "{}", true, r.hooks(), 1));
  EXPECT_FALSE(handle_command(t, "minder/other/cmd/estop", "{}", true, r.hooks(), 1));
}

json track(int id, const char* state, json person, const char* role) {
  return {{"id", id}, {"state", state}, {"identity", {{"person_id", person}, {"name", person.is_null() ? json() : json("Ann")}, {"role", role}}}};
}

TEST(MqttPresence, InViewMasterAndHomeAway) {
  Presence p(60);
  const auto t0 = Presence::Clock::now();
  EXPECT_TRUE(p.on_tracks({{"tracks", {track(1, "confirmed", 5, "master"), track(2, "confirmed", nullptr, "stranger"),
                                       track(3, "tentative", nullptr, "stranger")}}}, t0));
  EXPECT_EQ(p.state()["in_view"].size(), 1u);
  EXPECT_EQ(p.state()["in_view"][0]["person_id"], 5);
  EXPECT_EQ(p.state()["strangers"], 1);
  EXPECT_TRUE(p.state()["master_present"]);
  EXPECT_FALSE(p.on_tracks({{"tracks", {track(1, "occluded", 5, "master"), track(2, "confirmed", nullptr, "stranger")}}}, t0));
  const Person ann{5, "Ann", "master"};
  EXPECT_EQ(p.person_state(ann, t0)["state"], "home");
  EXPECT_TRUE(p.on_tracks({{"tracks", json::array()}}, t0));
  EXPECT_FALSE(p.state()["master_present"]);
  EXPECT_EQ(p.person_state(ann, t0 + std::chrono::seconds(30))["state"], "home");
  EXPECT_EQ(p.person_state(ann, t0 + std::chrono::seconds(61))["state"], "away");
  EXPECT_TRUE(p.person_state(ann, t0)["last_seen"].is_string());
  EXPECT_TRUE(p.person_state({9, "Bob", "known"}, t0)["last_seen"].is_null());
  EXPECT_TRUE(p.on_control({{"type", "control"}, {"state", "idle"}, {"mode", "stopped"}}));
  EXPECT_EQ(p.state()["mode"], "stopped");
  EXPECT_FALSE(p.on_control({{"type", "control"}, {"state", "idle"}, {"mode", "stopped"}, {"reason", "x"}}));
}

TEST(MqttDiscovery, OneDeviceWithItsEntitiesAndRemovablePeople) {
  const Topics t(params());
  const auto robot = robot_discovery(t, "hall.bot", "1.0", 1);
  ASSERT_EQ(robot.size(), 3u);
  EXPECT_EQ(robot[0].topic, "homeassistant/binary_sensor/minder_hall_bot/master_present/config");
  EXPECT_EQ(robot[2].topic, "homeassistant/button/minder_hall_bot/estop/config");
  for (const auto& m : robot) {
    EXPECT_TRUE(m.retain);
    const json c = json::parse(m.payload);
    EXPECT_EQ(c["device"]["identifiers"][0], "minder_hall_bot");
    EXPECT_EQ(c["availability_topic"], "minder/hall.bot/availability");
  }
  EXPECT_EQ(json::parse(robot[2].payload)["command_topic"], "minder/hall.bot/cmd/estop");
  const auto person = person_discovery(t, "hall.bot", "1.0", {5, "Ann", "master"}, 1);
  EXPECT_EQ(person.topic, "homeassistant/sensor/minder_hall_bot/person_5/config");
  EXPECT_EQ(json::parse(person.payload)["state_topic"], "minder/hall.bot/people/5");
  const auto gone = person_removal(t, 5, 1);
  EXPECT_EQ(gone.topic, person.topic);
  EXPECT_TRUE(gone.payload.empty());
  EXPECT_TRUE(gone.retain);
}

minder::core::Track core_track(int id, std::optional<std::int64_t> person, minder::core::Role role) {
  minder::core::Track t;
  t.id = id;
  t.state = minder::core::TrackState::confirmed;
  t.identity.person_id = person;
  if (person) t.identity.name = "Ann";
  t.identity.role = role;
  t.identity.window = 5;
  return t;
}

std::vector<std::string> kinds(const std::vector<json>& events) {
  std::vector<std::string> out;
  for (const auto& e : events) out.push_back(e["kind"]);
  return out;
}

TEST(SceneEvents, MasterPresentLeftGoneAndControlChanges) {
  minder::server::SceneEvents se(2.0);
  minder::core::FrameResult r;
  r.t = 0;
  r.tracks = {core_track(1, 5, minder::core::Role::master)};
  const json control = {{"state", "following"}, {"mode", "auto"}, {"reason", ""}};
  EXPECT_EQ(kinds(se.on_frame(r, control)), std::vector<std::string>{"master_present"});
  r.t = 1;
  r.tracks.clear();
  const auto left = se.on_frame(r, control);
  ASSERT_EQ(kinds(left), std::vector<std::string>{"identity_left"});
  EXPECT_EQ(left[0]["person_id"], 5);
  EXPECT_EQ(left[0]["role"], "master");
  r.t = 1.9;
  EXPECT_TRUE(se.on_frame(r, control).empty());  // within the grace after the last master frame (t = 0)
  r.t = 2.1;
  const json stopped = {{"state", "idle"}, {"mode", "stopped"}, {"reason", "e-stop"}};
  const auto later = se.on_frame(r, stopped);
  EXPECT_EQ(kinds(later), (std::vector<std::string>{"master_gone", "control"}));
  EXPECT_EQ(later[1]["mode"], "stopped");
  EXPECT_EQ(later[1]["reason"], "e-stop");
  for (const auto& e : later) EXPECT_EQ(e["type"], "event");
}

}  // namespace
