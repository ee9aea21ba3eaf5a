// The control endpoints on a real server: 503 without devices; with simulated devices the
// e-stop puts the robot in `stopped`, modes and manual commands are validated; a `control` patch
// rebuilds the loop over the same device links.
#include "support/app_fixture.hpp"
#include "support/http_client.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <thread>

namespace {

using minder::test::HttpClient;
using minder::test::RunningApp;
using nlohmann::json;
namespace http = boost::beast::http;

TEST(ApiControl, NeedsDevices) {
  RunningApp app;
  HttpClient c(app.port());
  const auto r = c.request(http::verb::post, "/api/v1/control/stop", "{}");
  EXPECT_EQ(r.status, 503u);
  EXPECT_EQ(r.json()["error"]["code"], "no_devices");
}

TEST(ApiControl, EStopModesAndManualCommandsWithSimulatedDevices) {
  RunningApp app(json{{"devices", {{"ptz", {{"driver", "sim"}}}, {"motors", {{"driver", "sim"}}}}}});
  HttpClient c(app.port());
  const auto stop = c.request(http::verb::post, "/api/v1/control/stop", "{}");
  ASSERT_EQ(stop.status, 200u) << stop.body;
  EXPECT_EQ(stop.json()["mode"], "stopped") << stop.body;  // the state machine idles while stopped
  EXPECT_EQ(c.get("/api/v1/control").json()["mode"], "stopped");

  EXPECT_EQ(c.request(http::verb::post, "/api/v1/control/mode", json{{"mode", "dance"}}.dump()).status, 422u);
  EXPECT_EQ(c.request(http::verb::post, "/api/v1/control/mode", json{{"mode", 3}}.dump()).json()["error"]["field"], "mode");
  // Manual commands only in manual mode.
  EXPECT_EQ(c.request(http::verb::post, "/api/v1/control/wheels",
                      json{{"left", 0.2}, {"right", 0.2}, {"duration_ms", 200}}.dump()).status, 409u);
  ASSERT_EQ(c.request(http::verb::post, "/api/v1/control/mode", json{{"mode", "manual"}}.dump()).status, 200u);
  const auto wheels = c.request(http::verb::post, "/api/v1/control/wheels",
                                json{{"left", 0.2}, {"right", 0.2}, {"duration_ms", 200}}.dump());
  EXPECT_EQ(wheels.status, 200u) << wheels.body;
  EXPECT_EQ(c.request(http::verb::post, "/api/v1/control/wheels",
                      json{{"left", 3}, {"right", 0.2}, {"duration_ms", 200}}.dump()).json()["error"]["field"], "left");
  EXPECT_EQ(c.request(http::verb::post, "/api/v1/control/stop", "{}").json()["mode"], "stopped");
}

// The messages the PTZ link has received so far (0 before it reports).
std::uint64_t ptz_messages_in(HttpClient& c) {
  const json ptz = c.get("/api/v1/devices/ptz").json();
  return ptz.contains("link") ? ptz["link"]["counters"].value("messages_in", std::uint64_t{0}) : 0;
}

TEST(ApiControl, AControlPatchRebuildsTheLoopOverTheSameDeviceLinks) {
  RunningApp app(json{{"devices", {{"ptz", {{"driver", "sim"}}}, {"motors", {{"driver", "sim"}}}}}});
  HttpClient c(app.port());
  // The PTZ link polls the head: wait until it has answered a good many times.
  std::uint64_t before = 0;
  for (int i = 0; i < 400 && (before = ptz_messages_in(c)) < 20; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(25));
  ASSERT_GE(before, 20u) << c.get("/api/v1/devices/ptz").body;
  ASSERT_EQ(c.get("/api/v1/control").json()["mode"], "auto");

  ASSERT_EQ(c.patch_json("/api/v1/config", {{"control", {{"mode", "manual"}}}}).status, 200u);
  json control;
  for (int i = 0; i < 200 && (control = c.get("/api/v1/control").json()).value("mode", "") != "manual"; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
  EXPECT_EQ(control["mode"], "manual") << "the new loop starts in the patched mode: " << control.dump();
  // A restarted link would count from zero again.
  EXPECT_GE(ptz_messages_in(c), before) << "the device links were restarted for a control change";
}

}  // namespace
