// GET /metrics on a real server: the Prometheus text format with the frame counters, per-stage
// and frame-to-message histograms, tracks, WebSocket clients, device links and HTTP requests by
// route and status; its access level; and the interval quantile the load benchmark uses.
#include "support/app_fixture.hpp"
#include "support/http_client.hpp"

#include <minder/server/metrics.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <sstream>
#include <thread>

namespace {

using minder::test::HttpClient;
using minder::test::RunningApp;
using nlohmann::json;

// "name{labels}" → value, for every sample line of an exposition.
std::map<std::string, double> samples(const std::string& text) {
  std::map<std::string, double> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const auto space = line.rfind(' ');
    out[line.substr(0, space)] = std::stod(line.substr(space + 1));
  }
  return out;
}

TEST(ApiMetrics, ExposesFramesLatenciesClientsDevicesAndRequests) {
  RunningApp app(json{{"devices", {{"ptz", {{"driver", "sim"}}}}},
                      {"api", {{"token", "write-token-1"}, {"read_token", "read-token-1"}}},
                      {"detector", {{"method", "haar"}}}});  // quick to set up
  HttpClient c(app.port());
  const std::map<std::string, std::string> auth = {{"Authorization", "Bearer read-token-1"}};
  EXPECT_EQ(c.get("/metrics").status, 401u);
  EXPECT_EQ(c.get("/api/v1/health").status, 200u);

  minder::test::WsClient ws(app.port(), "/api/v1/stream", auth);
  for (int i = 0; i < 5; ++i) (void)ws.read_type("tracks");

  minder::test::HttpResult r;
  std::map<std::string, double> m;
  // The simulated PTZ ("sim": the VISCA driver on a pty simulator) needs a moment to connect.
  for (int i = 0; i < 400; ++i) {
    r = c.get("/metrics", auth);
    ASSERT_EQ(r.status, 200u) << r.body;
    m = samples(r.body);
    if (m["minder_frame_to_message_seconds_count"] >= 5 && m["minder_frames_processed_total"] >= 5 && m.count("minder_device_link_up{device=\"ptz\",driver=\"visca\"}") &&
        m["minder_device_link_up{device=\"ptz\",driver=\"visca\"}"] == 1)
      break;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  EXPECT_EQ(r.headers.at("Content-Type"), minder::server::ServerMetrics::kContentType);
  EXPECT_NE(r.body.find("# TYPE minder_frames_processed_total counter"), std::string::npos);
  EXPECT_NE(r.body.find("# TYPE minder_stage_duration_seconds histogram"), std::string::npos);
  EXPECT_GE(m["minder_frames_processed_total"], 5);
  EXPECT_GE(m["minder_frames_captured_total"], m["minder_frames_processed_total"]);
  EXPECT_TRUE(m.count("minder_frames_dropped_total"));
  EXPECT_GE(m["minder_stage_duration_seconds_count{stage=\"tracking\"}"], 5);
  EXPECT_EQ(m["minder_stage_duration_seconds_bucket{stage=\"tracking\",le=\"+Inf\"}"],
            m["minder_stage_duration_seconds_count{stage=\"tracking\"}"]);
  EXPECT_GE(m["minder_frame_to_message_seconds_count"], 5);
  EXPECT_GT(m["minder_frame_to_message_seconds_sum"], 0);
  EXPECT_TRUE(m.count("minder_tracks{state=\"confirmed\"}"));
  EXPECT_TRUE(m.count("minder_identities{role=\"stranger\"}"));
  EXPECT_EQ(m["minder_ws_clients"], 1);
  EXPECT_TRUE(m.count("minder_ws_dropped_messages_total"));
  EXPECT_EQ(m["minder_device_link_up{device=\"ptz\",driver=\"visca\"}"], 1) << r.body;
  EXPECT_EQ(m["minder_device_link_state{device=\"ptz\",state=\"connected\"}"], 1);
  EXPECT_TRUE(m.count("minder_device_errors_total{device=\"ptz\",kind=\"timeout\"}"));
  EXPECT_EQ(m["minder_http_requests_total{route=\"/api/v1/health\",status=\"200\"}"], 1);
  EXPECT_GE(m["minder_http_requests_total{route=\"/metrics\",status=\"401\"}"], 1);
  EXPECT_GE(m["minder_http_requests_total{route=\"/api/v1/stream\",status=\"101\"}"], 1);
}

minder::server::HistogramCounts counts(std::vector<std::uint64_t> cumulative) {
  minder::server::HistogramCounts h;
  h.upper_bounds = {0.01, 0.02, 0.05, std::numeric_limits<double>::infinity()};
  h.count = cumulative.back();
  h.cumulative = std::move(cumulative);
  return h;
}

TEST(ApiMetrics, IntervalQuantileInterpolatesInsideTheBucket) {
  const auto before = counts({10, 10, 10, 10});
  // 100 new observations: 50 ≤ 10 ms, 40 in (10, 20] ms, 10 in (20, 50] ms.
  const auto after = counts({60, 100, 110, 110});
  EXPECT_NEAR(*minder::server::histogram_quantile(before, after, 0.5), 0.01, 1e-12);
  EXPECT_NEAR(*minder::server::histogram_quantile(before, after, 0.7), 0.015, 1e-12);
  EXPECT_NEAR(*minder::server::histogram_quantile(before, after, 0.95), 0.035, 1e-12);
  EXPECT_FALSE(minder::server::histogram_quantile(after, after, 0.5));
  // Beyond the last finite bound the quantile is that bound.
  EXPECT_NEAR(*minder::server::histogram_quantile(before, counts({10, 10, 10, 20}), 0.99), 0.05, 1e-12);
}

TEST(ApiMetrics, HistogramReadBackFromTheTextIsTheOneObserved) {
  minder::server::ServerMetrics m;
  for (const double ms : {0.3, 4.0, 4.5, 18.0, 70.0, 900.0, 20000.0}) m.on_delivered(ms, ms / 2);
  const std::string text = m.render({});
  const auto direct = m.frame_to_message();
  const auto parsed = minder::server::parse_histogram(text, "minder_frame_to_message_seconds");
  ASSERT_FALSE(direct.upper_bounds.empty());
  EXPECT_EQ(parsed.upper_bounds, direct.upper_bounds);
  EXPECT_TRUE(std::isinf(parsed.upper_bounds.back()));
  EXPECT_EQ(parsed.cumulative, direct.cumulative);
  EXPECT_EQ(parsed.count, 7u);
  EXPECT_NEAR(parsed.sum, direct.sum, 1e-9);
  // The other histogram of the same text is read on its own, and an absent one is empty.
  EXPECT_EQ(minder::server::parse_histogram(text, "minder_publish_to_message_seconds").cumulative,
            m.publish_to_message().cumulative);
  const auto absent = minder::server::parse_histogram(text, "minder_no_such_seconds");
  EXPECT_TRUE(absent.upper_bounds.empty());
  EXPECT_EQ(absent.count, 0u);
}

}  // namespace
