// /api/v1/devices on a real server with simulated devices behind pseudo-terminals.
#include "support/app_fixture.hpp"
#include "support/http_client.hpp"

#include <gtest/gtest.h>

#include <thread>

namespace {

using minder::test::HttpClient;
using minder::test::RunningApp;
using nlohmann::json;

TEST(ApiDevices, NoDevicesByDefault) {
  RunningApp app;
  HttpClient c(app.port());
  EXPECT_TRUE(c.get("/api/v1/devices").json()["devices"].empty());
  EXPECT_EQ(c.get("/api/v1/devices/ptz").status, 404u);
}

TEST(ApiDevices, SimulatedDevicesConnectAndReport) {
  RunningApp app(json{{"devices",
                       {{"ptz", {{"driver", "sim"}}},
                        {"laser", {{"driver", "sim"}}},
                        {"motors", {{"driver", "sim"}}},
                        {"sonar", {{"driver", "sim"}}}}}});
  HttpClient c(app.port());
  json list;
  for (int i = 0; i < 200; ++i) {
    list = c.get("/api/v1/devices").json()["devices"];
    const bool all = list.size() == 4 && std::all_of(list.begin(), list.end(), [](const json& d) {
                        return d.value("status", "") == "connected";
                      });
    if (all) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
  }
  ASSERT_EQ(list.size(), 4u) << list.dump();
  for (const auto& d : list) EXPECT_EQ(d["status"], "connected") << d.dump();
  const json ptz = c.get("/api/v1/devices/ptz").json();
  EXPECT_TRUE(ptz.contains("link")) << ptz.dump();
  EXPECT_EQ(c.get("/api/v1/status").json()["devices"].size(), 4u);
  EXPECT_EQ(c.get("/api/v1/devices/teleporter").status, 404u);
}

TEST(ApiDevices, BadDeviceConfigIsRejectedWithTheKey) {
  RunningApp app;
  HttpClient c(app.port());
  const auto r = c.patch_json("/api/v1/config", {{"devices", {{"motors", {{"driver", "sim"}, {"left_channel", 1}, {"right_channel", 1}}}}}});
  EXPECT_EQ(r.status, 400u) << r.body;
  EXPECT_NE(r.json()["error"]["field"].get<std::string>().find("devices.motors"), std::string::npos) << r.body;
  EXPECT_TRUE(c.get("/api/v1/config").json()["devices"]["motors"].is_null());
}

}  // namespace
