// An App started on the simulated robot (source "sim"), over the real HTTP API: its four devices
// connect through the serial drivers, the household is enrolled from rendered views and visible in
// the gallery (the master and the friends) with the master set, and perception tracks and names the master in the rendered view.
#include "support/app_fixture.hpp"
#include "support/http_client.hpp"

#include <minder/server/sim/sim_household.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <thread>

namespace {

using minder::test::HttpClient;
using minder::test::RunningApp;
using nlohmann::json;

template <class Pred>
bool within(std::chrono::seconds bound, Pred pred) {
  const auto end = std::chrono::steady_clock::now() + bound;
  while (std::chrono::steady_clock::now() < end) {
    if (pred()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return pred();
}

TEST(ApiSim, DevicesTracksAndAnEnrolledMaster) {
  RunningApp app(json{{"source", {{"spec", "sim"}}}});
  HttpClient c(app.port());
  json devices;
  EXPECT_TRUE(within(std::chrono::seconds(10), [&] {
    devices = c.get("/api/v1/devices").json()["devices"];
    return devices.size() == 4 && std::all_of(devices.begin(), devices.end(), [](const json& d) {
             return d.value("status", "") == "connected";
           });
  })) << devices.dump();
  for (const auto& d : devices) EXPECT_NE(d["port"].get<std::string>().find("minder-sim-"), std::string::npos) << d.dump();

  json people;
  ASSERT_TRUE(within(std::chrono::seconds(30), [&] {
    people = c.get("/api/v1/people").json()["people"];
    return people.size() == 1 + minder::server::sim::kFriends;
  })) << people.dump();
  const json& list = people;
  const auto master = std::find_if(list.begin(), list.end(), [](const json& p) { return p["name"] == "master"; });
  ASSERT_NE(master, list.end()) << list.dump();
  EXPECT_EQ((*master)["role"], "master");
  EXPECT_GE((*master)["samples"].get<int>(), 3);
  EXPECT_EQ(c.get("/api/v1/master").json()["person"]["id"], (*master)["id"]) << c.get("/api/v1/master").body;

  json tracks;
  EXPECT_TRUE(within(std::chrono::seconds(30), [&] {
    tracks = c.get("/api/v1/tracks").json();
    return std::any_of(tracks["tracks"].begin(), tracks["tracks"].end(), [](const json& t) {
      return t["identity"].value("role", "") == "master";
    });
  })) << tracks.dump();
  const json control = c.get("/api/v1/control").json();
  EXPECT_NE(control["state"], "idle") << control.dump();
  EXPECT_NE(c.get("/api/v1/status").json()["velocity_bound_mps"], nullptr);
}

}  // namespace
