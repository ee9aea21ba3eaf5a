// The control endpoints on a real server: 503 without devices; with simulated devices the
// e-stop puts the robot in `stopped`, modes and manual commands are validated.
#include "support/app_fixture.hpp"
#include "support/http_client.hpp"

#include <gtest/gtest.h>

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

}  // namespace
