// Laser people in the running application, on the simulated robot (source "sim"): the simulated
// laser's scans go through the SCIP 2.0 driver to the people service, which reports the people of
// the room over GET /api/v1/persons and the `persons` stream topic, the master's laser person
// carrying the identity recognition gave the master's face; PUT /api/v1/master with that
// person's laser track id makes its face track the follow target.
#include "support/app_fixture.hpp"
#include "support/http_client.hpp"
#include "support/hw_wait.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace {

using minder::test::HttpClient;
using minder::test::RunningApp;
using nlohmann::json;

const json* master_of(const json& message) {
  for (const auto& p : message["persons"])
    if (p["identity"].is_object() && p["identity"]["role"] == "master") return &p;
  return nullptr;
}

TEST(ApiPersons, ReportsTheSimulatedPeopleWithTheMastersIdentity) {
  RunningApp app(json{{"source", {{"spec", "sim"}}}});
  HttpClient c(app.port());
  json persons;
  ASSERT_TRUE(minder::test::eventually([&] {
    persons = c.get("/api/v1/persons").json();
    return master_of(persons) != nullptr;
  }, std::chrono::seconds(120))) << persons.dump().substr(0, 2000);
  EXPECT_EQ(persons["type"], "persons");
  EXPECT_TRUE(persons["enabled"].get<bool>());
  EXPECT_EQ(persons["laser"], "scip2");  // the rig's URG-04LX simulator
  EXPECT_GT(persons["scan"]["ranges_m"].size(), 600u);  // the URG-04LX's 682 beams
  // The scan's leg candidates are reported; a single scan may hold none (a track coasts through
  // it), so any message of the next seconds will do.
  EXPECT_TRUE(minder::test::eventually([&] { return !c.get("/api/v1/persons").json()["legs"].empty(); },
                                       std::chrono::seconds(30)));
  const json master = *master_of(persons);
  EXPECT_EQ(master["identity"]["name"], "master");
  // In the room, ahead of the robot's laser, with a position it is sure of to a few decimetres.
  const double range = master["range_m"].get<double>();
  EXPECT_GT(range, 0.2);
  EXPECT_LT(range, 6.0);
  EXPECT_LT(master["position_sd_m"].get<double>(), 0.5);
  EXPECT_LE(std::abs(master["bearing_deg"].get<double>()), 120.0);

  // The stream topic carries the same.
  minder::test::WsClient ws(app.port());
  ws.send({{"subscribe", {"persons"}}});
  (void)ws.read_type("subscribed");
  bool streamed = false;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!streamed && std::chrono::steady_clock::now() < deadline) streamed = master_of(ws.read_type("persons")) != nullptr;
  EXPECT_TRUE(streamed);

  // Designating the master's laser person makes the control loop follow that person.
  json answer;
  ASSERT_TRUE(minder::test::eventually([&] {
    const json now = c.get("/api/v1/persons").json();
    const json* m = master_of(now);
    if (!m) return false;
    const auto r = c.request(boost::beast::http::verb::put, "/api/v1/master", json{{"laser_track_id", (*m)["id"]}}.dump());
    if (r.status != 200) return false;
    answer = r.json();
    return true;
  }, std::chrono::seconds(60)));
  EXPECT_TRUE(answer["laser_track_id"].is_number_integer()) << answer.dump();
  // GET /api/v1/master reports the designation (it lasts while the master's laser track does).
  const json designated = c.get("/api/v1/master").json();
  EXPECT_EQ(designated["laser_track_id"], answer["laser_track_id"]) << designated.dump();
  EXPECT_TRUE(designated.contains("person") && designated.contains("track_id")) << designated.dump();
  EXPECT_TRUE(minder::test::eventually([&] {
    const json control = c.get("/api/v1/control").json();
    return control.contains("target_person") && control["target_person"]["id"] == answer["laser_track_id"];
  }, std::chrono::seconds(30)));

  // The people section is live config: a valid patch is taken, a bad one refused naming the key.
  EXPECT_EQ(c.patch_json("/api/v1/config", json{{"people", {{"gate_deg", 12}}}}).status, 200u);
  const auto bad = c.patch_json("/api/v1/config", json{{"people", {{"gate_deg", 0}}}});
  EXPECT_EQ(bad.status, 400u);
  EXPECT_NE(bad.body.find("people.gate_deg"), std::string::npos) << bad.body;
}

}  // namespace
