// minderd with its PTZ on the network: devices.ptz.transport udp (Sony VISCA over IP) and tcp,
// driving the simulated network camera on 127.0.0.1 through the API, and the e-stop halting it.
#include "support/app_fixture.hpp"
#include "support/http_client.hpp"
#include "support/hw_wait.hpp"

#include <minder/hardware/sim/visca_ip_sim.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace {

using minder::test::eventually;
using minder::test::HttpClient;
using minder::test::RunningApp;
using nlohmann::json;
namespace http = minder::test::http;
namespace hw = minder::hw;
namespace sim = minder::hw::sim;

void drives_the_camera(sim::IpTransport transport, const std::string& name) {
  sim::ViscaIpSimParams params;
  params.transport = transport;
  params.clock = sim::steady_clock(4.0);
  sim::ViscaIpSim camera({hw::PtzModel::evi_d30, 1}, params);
  RunningApp app(json{{"devices",
                       {{"ptz",
                         {{"driver", "visca"},
                          {"transport", name},
                          {"host", "127.0.0.1"},
                          {"port", camera.port()},
                          {"poll_period_ms", 20}}},
                        {"link", {{"backoff_initial_ms", 10}, {"backoff_max_ms", 100}}}}}});
  HttpClient c(app.port());
  const auto ptz = [&] { return c.get("/api/v1/devices/ptz").json(); };
  ASSERT_TRUE(eventually([&] { return ptz()["link"]["status"] == "connected"; })) << ptz().dump();
  EXPECT_EQ(ptz()["link"]["port"], name + "://127.0.0.1:" + std::to_string(camera.port()));
  EXPECT_EQ(ptz()["link"]["driver"], "visca");

  ASSERT_EQ(c.request(http::verb::post, "/api/v1/control/mode", json{{"mode", "manual"}}.dump()).status, 200u);
  const auto move = c.request(http::verb::post, "/api/v1/control/ptz", json{{"pan_deg", 30.0}, {"tilt_deg", -5.0}}.dump());
  ASSERT_EQ(move.status, 200u) << move.body;
  ASSERT_TRUE(eventually([&] {
    const auto p = ptz()["ptz"];
    return p["pan_deg"].is_number() && std::abs(p["pan_deg"].get<double>() - 30.0) < 0.2 &&
           std::abs(p["tilt_deg"].get<double>() + 5.0) < 0.2;
  })) << ptz().dump();
  EXPECT_NEAR(camera.with([](sim::ViscaDevice& d) { return d.state().pan_deg; }), 30.0, 0.12);

  ASSERT_EQ(c.request(http::verb::post, "/api/v1/control/ptz", json{{"pan_speed", 20.0}}.dump()).status, 200u);
  ASSERT_TRUE(eventually([&] { return camera.with([](sim::ViscaDevice& d) { return d.state().pan_dps > 0.0; }); }));
  ASSERT_EQ(c.request(http::verb::post, "/api/v1/control/stop", "{}").status, 200u);
  ASSERT_TRUE(eventually([&] { return camera.with([](sim::ViscaDevice& d) { return d.state().pan_dps == 0.0; }); }));
  EXPECT_EQ(ptz()["link"]["counters"]["errors"], 0);
}

TEST(ApiViscaIp, MinderdDrivesAUdpCamera) { drives_the_camera(sim::IpTransport::udp, "udp"); }
TEST(ApiViscaIp, MinderdDrivesATcpCamera) { drives_the_camera(sim::IpTransport::tcp, "tcp"); }

TEST(ApiViscaIp, ANetworkTransportWithoutAHostIsRejectedWithTheKey) {
  RunningApp app;
  HttpClient c(app.port());
  const auto r = c.patch_json("/api/v1/config", {{"devices", {{"ptz", {{"transport", "udp"}}}}}});
  EXPECT_EQ(r.status, 400u) << r.body;
  EXPECT_EQ(r.json()["error"]["field"], "devices.ptz.host") << r.body;
}

}  // namespace
