// The WebSocket stream of a real server: hello, per-frame messages, subscriptions, JPEG frames,
// bad client messages, and a slow reader that must not slow the core or other clients.
#include "support/app_fixture.hpp"
#include "support/http_client.hpp"

#include <boost/system/system_error.hpp>
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <sys/socket.h>

#include <thread>

namespace {

using minder::test::HttpClient;
using minder::test::RunningApp;
using minder::test::WsClient;
using nlohmann::json;

TEST(ApiStream, HelloThenOneTracksMessagePerFrameInOrder) {
  RunningApp app;
  WsClient ws(app.port());
  const json hello = ws.read().json();
  EXPECT_EQ(hello["type"], "hello");
  EXPECT_EQ(hello["version"], MINDER_VERSION);
  EXPECT_NE(std::find(hello["topics"].begin(), hello["topics"].end(), "frames"), hello["topics"].end());
  std::int64_t last = -1;  // the first frame of a source is seq 0
  for (int i = 0; i < 10; ++i) {
    const json m = ws.read_type("tracks");
    EXPECT_TRUE(m.contains("t"));
    EXPECT_TRUE(m["tracks"].is_array());
    EXPECT_GT(m["seq"].get<std::int64_t>(), last);
    last = m["seq"].get<std::int64_t>();
  }
}

TEST(ApiStream, DevicesAndStatusTopicsPublishOnceASecond) {
  RunningApp app;
  WsClient ws(app.port());
  (void)ws.read_type("hello");
  ws.send({{"subscribe", {"devices", "status"}}});
  (void)ws.read_type("subscribed");
  const json devices = ws.read_type("devices");
  EXPECT_TRUE(devices["devices"].is_array());
  const json status = ws.read_type("status");
  EXPECT_TRUE(status["frames"].contains("processed_fps")) << status.dump();
  EXPECT_EQ(status["version"], MINDER_VERSION);
  // The next status message comes a second of frame time later (30 fps source).
  const json next = ws.read_type("status", 2000);
  EXPECT_GE(next["t"].get<double>() - status["t"].get<double>(), 1.0 - 1e-6);
}

// A client that stops reading also stops answering the server's pings: after
// api.ws_idle_timeout_s the server closes it, and a reading client stays.
TEST(ApiStream, AClientThatStopsReadingIsClosedAfterTheIdleTimeout) {
  RunningApp app(json{{"api", {{"ws_idle_timeout_s", 1}}}});
  HttpClient http(app.port());
  WsClient stalled(app.port());
  (void)stalled.read_type("hello");
  stalled.send({{"subscribe", {"frames", "tracks"}}, {"fps", 30}});
  WsClient reading(app.port());
  const auto clients = [&] { return http.get("/api/v1/status").json()["stream"]["clients"].get<int>(); };
  ASSERT_EQ(clients(), 2);
  bool closed = false;
  for (int i = 0; i < 600 && !closed; ++i) {  // the reader keeps answering pings while it reads
    (void)reading.read_type("tracks");
    closed = clients() == 1;
  }
  EXPECT_TRUE(closed) << "the stalled client is still connected";
  EXPECT_EQ(reading.read_type("tracks")["type"], "tracks");
}

TEST(ApiStream, FramesOnlyAfterSubscribingAndTheyDecode) {
  RunningApp app;
  WsClient ws(app.port());
  (void)ws.read_type("hello");
  // Unsubscribed from frames by default: only text arrives.
  for (int i = 0; i < 5; ++i) EXPECT_FALSE(ws.read().binary);
  ws.send({{"subscribe", {"frames"}}, {"fps", 10}});
  const json ack = ws.read_type("subscribed");
  EXPECT_EQ(ack["topics"], json::array({"frames"}));
  EXPECT_DOUBLE_EQ(ack["fps"].get<double>(), 10.0);
  const json header = ws.read_type("frame");
  EXPECT_EQ(header["width"], 160);
  EXPECT_EQ(header["height"], 120);
  const auto jpeg = ws.read();
  ASSERT_TRUE(jpeg.binary);
  const cv::Mat img = cv::imdecode(std::vector<uchar>(jpeg.data.begin(), jpeg.data.end()), cv::IMREAD_COLOR);
  EXPECT_EQ(img.size(), cv::Size(160, 120));
  // Paced to the requested 10 fps on the source's 30 fps clock: consecutive frames >= 0.1 s apart.
  const json next = ws.read_type("frame");
  EXPECT_GE(next["t"].get<double>() - header["t"].get<double>(), 0.1 - 1e-6);
}

TEST(ApiStream, BadClientMessagesGetErrorsAndTheStreamGoesOn) {
  RunningApp app;
  WsClient ws(app.port());
  (void)ws.read_type("hello");
  ws.send_text("{not json");
  EXPECT_EQ(ws.read_type("error")["error"]["code"], "bad_json");
  ws.send({{"subscribe", {"tracks", "gossip"}}});
  const json e = ws.read_type("error");
  EXPECT_EQ(e["error"]["field"], "subscribe");
  ws.send({{"subscribe", {"tracks"}}, {"fps", -1}});
  EXPECT_EQ(ws.read_type("error")["error"]["field"], "fps");
  EXPECT_EQ(ws.read_type("tracks")["type"], "tracks");
}

TEST(ApiStream, StreamNeedsTheReadTokenWhenOneIsSet) {
  RunningApp app(json{{"api", {{"token", "writer-token"}, {"read_token", "reader-token"}}}});
  EXPECT_THROW(WsClient(app.port()), boost::system::system_error);
  WsClient by_query(app.port(), "/api/v1/stream?access_token=reader-token");
  EXPECT_EQ(by_query.read_type("hello")["type"], "hello");
  WsClient by_header(app.port(), "/api/v1/stream", {{"Authorization", "Bearer reader-token"}});
  EXPECT_EQ(by_header.read_type("hello")["type"], "hello");
}

// Subscribes `c` to frames and tracks at 30 fps through a tiny receive buffer (so TCP backs up
// quickly); the test then never reads it.
void subscribe_and_stop_reading(WsClient& c) {
  const int small = 4096;
  ::setsockopt(c.native_handle(), SOL_SOCKET, SO_RCVBUF, &small, sizeof small);
  c.send({{"subscribe", {"frames", "tracks"}}, {"fps", 30}});
}

// Reads `reader`'s tracks messages, one GET /api/v1/status after each, until `done(status)` or
// `limit` messages; the last status.
template <class Done>
json status_while_reading(HttpClient& http, WsClient& reader, int limit, Done done) {
  (void)reader.read_type("hello");
  json status;
  for (int i = 0; i < limit; ++i) {
    (void)reader.read_type("tracks");
    status = http.get("/api/v1/status").json();
    if (done(status)) break;
  }
  return status;
}

// A client that subscribes to 640x480 frames and never reads. Its queue overflows and drops
// its own oldest telemetry; the core keeps processing every frame and a normal client keeps
// getting fresh messages.
// The skin detector keeps the core's own cost far below the 30 fps frame interval, so any
// shortfall would come from the slow client.
TEST(ApiStream, ASlowReaderDoesNotSlowTheCoreOrOtherClients) {
  // 15 fps leaves the core a wide margin even on a busy test machine.
  RunningApp app(json{{"source", {{"spec", "synthetic?width=640&height=480&fps=15"}}},
                      {"detector", {{"method", "skin"}}},
                      {"stream", {{"max_frame_fps", 30}, {"jpeg_quality", 95}}},
                      {"api", {{"ws_queue_limit", 8}}}});
  HttpClient http(app.port());
  WsClient slow(app.port());
  subscribe_and_stop_reading(slow);
  WsClient fast(app.port());
  const json status = status_while_reading(http, fast, 300, [](const json& s) {
    return s["stream"]["dropped"].get<std::uint64_t>() > 20 && s["frames"]["processed"].get<int>() > 60;
  });
  EXPECT_GT(status["stream"]["dropped"].get<std::uint64_t>(), 20u) << status.dump();
  // Latest-frame-wins hardly had to drop: the core kept up with the source.
  const auto processed = status["frames"]["processed"].get<double>();
  const auto submitted = status["frames"]["submitted"].get<double>();
  EXPECT_GE(processed, 0.9 * submitted) << status.dump();
  // The fast client is current: its next tracks message is within a few frames of the newest.
  const auto fresh = fast.read_type("tracks")["seq"].get<std::uint64_t>();
  const auto newest = http.get("/api/v1/tracks").json()["seq"].get<std::uint64_t>();
  EXPECT_LE(newest - std::min(newest, fresh), 10u);
}

// A reader that stops reading is the server's to drop for after a bounded amount of data: the
// socket's send buffer is bounded (api.ws_send_buffer_bytes), so the kernel cannot absorb
// megabytes of small frames (seconds of video on loopback) before the session's own
// drop-oldest queue sees any backpressure, and the reader's view would be that old.
TEST(ApiStream, AReaderThatStopsIsDroppedForAfterABoundedBacklog) {
  RunningApp app(json{{"source", {{"spec", "synthetic?width=160&height=120&fps=30"}}},
                      {"detector", {{"method", "skin"}}},
                      {"stream", {{"max_frame_fps", 30}}},
                      {"api", {{"ws_queue_limit", 8}, {"ws_send_buffer_bytes", 65536}}}});
  HttpClient http(app.port());
  WsClient stopped(app.port());
  subscribe_and_stop_reading(stopped);
  // Frames of 160x120 are a few KiB each: 300 of them (10 s) are about a megabyte, which an
  // unbounded loopback send buffer holds whole without a single drop.
  WsClient fast(app.port());
  const json status =
      status_while_reading(http, fast, 600, [](const json& s) { return s["frames"]["processed"].get<int>() > 300; });
  EXPECT_GT(status["stream"]["frames_encoded"].get<std::uint64_t>(), 200u) << status.dump();
  EXPECT_GT(status["stream"]["dropped"].get<std::uint64_t>(), 0u) << status.dump();
}

}  // namespace
