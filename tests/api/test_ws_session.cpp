// WsSession over Beast's test stream: the hello, subscriptions, the bounded queue and its drop
// policy, replies that are never dropped, closing, idle timeouts and injected I/O failures.
#include "support/api_test_stream.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>

namespace minder::api::test_support {
namespace {

using nlohmann::json;

std::shared_ptr<ServerContext> stream_context(ServerPolicy policy = {}) {
  return session_context(std::make_shared<Router>(), std::move(policy));
}

void publish_tracks(Broadcaster& b, std::uint64_t first, std::uint64_t count) {
  for (std::uint64_t seq = first; seq < first + count; ++seq)
    b.publish("tracks", json{{"type", "tracks"}, {"seq", seq}}.dump(), seq, static_cast<double>(seq) / 30.0);
}

// A client whose hello has been read.
struct Greeted {
  explicit Greeted(ServerPolicy policy = {}, const std::function<void(TestStream&)>& configure = {})
      : context(stream_context(std::move(policy))), client(ioc, context, nullptr, configure) {
    EXPECT_TRUE(client.ok());
    hello = client.read();
  }
  net::io_context ioc;
  std::shared_ptr<ServerContext> context;
  WsTestClient client;
  std::optional<std::string> hello;
};

std::vector<json> parsed(const std::vector<std::string>& texts) {
  std::vector<json> out;
  for (const auto& t : texts) out.push_back(json::parse(t));
  return out;
}

std::vector<std::uint64_t> seqs_of(const std::vector<json>& messages, const std::string& type) {
  std::vector<std::uint64_t> out;
  for (const auto& m : messages)
    if (m["type"] == type) out.push_back(m["seq"].get<std::uint64_t>());
  return out;
}

TEST(WsSession, GreetsJoinsAndDeliversInOrder) {
  Greeted g;
  auto& [ioc, context, client, hello] = g;
  EXPECT_EQ(json::parse(hello.value())["type"], "hello");
  EXPECT_EQ(context->broadcaster->clients(), 1u);

  publish_tracks(*context->broadcaster, 1, 5);
  context->broadcaster->publish("frames", "{}", 6, 0.2);  // frames only when subscribed
  const auto got = parsed(client.read_all());
  EXPECT_EQ(seqs_of(got, "tracks"), (std::vector<std::uint64_t>{1, 2, 3, 4, 5}));
  EXPECT_EQ(got.size(), 5u);
  EXPECT_EQ(context->broadcaster->dropped_total(), 0u);
}

TEST(WsSession, ASubscriptionChoosesTheTopicsAndBadMessagesGetErrors) {
  Greeted g;
  auto& [ioc, context, client, hello] = g;

  client.send("not json");
  EXPECT_EQ(json::parse(client.read().value())["error"]["code"], "bad_json");
  client.send(R"({"subscribe":["weather"]})");
  EXPECT_EQ(json::parse(client.read().value())["error"]["field"], "subscribe");
  client.send(R"({"subscribe":["control"]})");
  const json subscribed = json::parse(client.read().value());
  EXPECT_EQ(subscribed["type"], "subscribed");
  EXPECT_EQ(subscribed["topics"], json::array({"control"}));

  publish_tracks(*context->broadcaster, 1, 3);
  context->broadcaster->publish("control", R"({"type":"control","seq":4})", 4, 0.1);
  const auto got = parsed(client.read_all());
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0]["type"], "control");
}

// Frames go to a client at the rate it asked for, each JPEG right after its own header even when
// the link splits every write and telemetry is queued around them.
TEST(WsSession, FramesArePacedPerClientAndEachJpegFollowsItsHeader) {
  Greeted g({}, [](TestStream& server) { server.write_size(5); });
  auto& [ioc, context, client, hello] = g;
  client.send(R"({"subscribe":["frames","tracks"],"fps":10})");
  EXPECT_EQ(json::parse(client.read().value())["fps"], 10);
  for (std::uint64_t seq = 0; seq < 5; ++seq) {
    const double t = 0.05 * static_cast<double>(seq);
    context->broadcaster->publish_frame(json{{"type", "frame"}, {"seq", seq}}.dump(), "jpeg" + std::to_string(seq), seq, t);
    context->broadcaster->publish("tracks", json{{"type", "tracks"}, {"seq", seq}}.dump(), seq, t);
  }
  std::vector<std::string> frames;
  std::size_t tracks = 0;
  for (auto m = client.read_message(); m; m = client.read_message()) {
    ASSERT_FALSE(m->binary) << "a JPEG without its header";
    const json j = json::parse(m->data);
    if (j["type"] == "tracks") {
      ++tracks;
      continue;
    }
    const auto jpeg = client.read_message();
    ASSERT_TRUE(jpeg && jpeg->binary) << "the header of frame " << j["seq"] << " is not followed by its JPEG";
    EXPECT_EQ(jpeg->data, "jpeg" + j["seq"].dump());
    frames.push_back(jpeg->data);
  }
  EXPECT_EQ(frames, (std::vector<std::string>{"jpeg0", "jpeg2", "jpeg4"}));  // 10 fps of a 20 fps source
  EXPECT_EQ(tracks, 5u);
}

// A burst far beyond the queue limit reaches the session before any of its writes completes, and
// the server end writes 7 bytes at a time (a slow link). The client gets the message in flight,
// one `dropped` report and the newest telemetry, in order; the report's count is every drop.
TEST(WsSession, AFullQueueDropsTheOldestTelemetryAndReportsTheTotal) {
  ServerPolicy policy;
  policy.ws_queue_limit = 8;
  Greeted g(policy, [](TestStream& server) { server.write_size(7); });
  auto& [ioc, context, client, hello] = g;

  constexpr std::uint64_t kBurst = 100;
  publish_tracks(*context->broadcaster, 1, kBurst);
  const auto got = parsed(client.read_all());
  const auto seqs = seqs_of(got, "tracks");
  ASSERT_FALSE(seqs.empty());
  EXPECT_LE(seqs.size(), policy.ws_queue_limit);
  EXPECT_TRUE(std::is_sorted(seqs.begin(), seqs.end()));
  EXPECT_EQ(seqs.front(), 1u);       // already being written when the burst came
  EXPECT_EQ(seqs.back(), kBurst);    // the newest is never the one dropped
  const std::uint64_t dropped = kBurst - seqs.size();
  EXPECT_EQ(context->broadcaster->dropped_total(), dropped);
  const auto report = std::find_if(got.begin(), got.end(), [](const json& m) { return m["type"] == "dropped"; });
  ASSERT_NE(report, got.end());
  EXPECT_EQ((*report)["dropped"].get<std::uint64_t>(), dropped);
  EXPECT_EQ(std::count_if(got.begin(), got.end(), [](const json& m) { return m["type"] == "dropped"; }), 1);

  // The queue has drained: the next message is delivered, not dropped.
  publish_tracks(*context->broadcaster, kBurst + 1, 1);
  EXPECT_EQ(json::parse(client.read().value())["seq"], kBurst + 1);
  EXPECT_EQ(context->broadcaster->dropped_total(), dropped);
}

// The client's own messages are answered even while telemetry overflows the queue.
TEST(WsSession, RepliesAreNeverDropped) {
  ServerPolicy policy;
  policy.ws_queue_limit = 4;
  Greeted g(policy, [](TestStream& server) { server.write_size(5); });
  auto& [ioc, context, client, hello] = g;

  for (int i = 0; i < 3; ++i) {
    publish_tracks(*context->broadcaster, 1 + 50 * static_cast<std::uint64_t>(i), 50);
    client.send("{}");
  }
  const auto got = parsed(client.read_all());
  EXPECT_EQ(std::count_if(got.begin(), got.end(), [](const json& m) { return m["type"] == "error"; }), 3);
  EXPECT_GT(context->broadcaster->dropped_total(), 0u);
}

// Shutdown: every session writes what it has queued, then closes with 1001 (going away).
TEST(WsSession, CloseAllDrainsTheQueueThenClosesAsGoingAway) {
  Greeted g;
  auto& [ioc, context, client, hello] = g;

  publish_tracks(*context->broadcaster, 1, 3);
  context->broadcaster->close_all();
  const auto got = parsed(client.read_all());
  EXPECT_EQ(seqs_of(got, "tracks"), (std::vector<std::uint64_t>{1, 2, 3}));
  EXPECT_EQ(client.error(), websocket::error::closed);
  EXPECT_EQ(client.stream().reason().code, websocket::close_code::going_away);
  drain(ioc);
  EXPECT_EQ(context->broadcaster->clients(), 0u);
  EXPECT_EQ(context->connections.load(), 0u);
}

// A client that stops reading also stops answering pings: after api.ws_idle_timeout the session
// closes it and ends. A client that keeps reading answers the pings and stays.
TEST(WsSession, AClientThatStopsReadingIsClosedAfterTheIdleTimeout) {
  net::io_context ioc;
  ServerPolicy policy;
  policy.ws_idle_timeout = std::chrono::milliseconds(100);
  auto context = stream_context(policy);
  WsTestClient stalled(ioc, context);
  WsTestClient reading(ioc, context);
  ASSERT_TRUE(stalled.ok() && reading.ok());
  (void)stalled.read();
  (void)reading.read();
  ASSERT_EQ(context->connections.load(), 2u);

  std::size_t pings = 0;
  reading.stream().control_callback([&](websocket::frame_type kind, beast::string_view) {
    if (kind == websocket::frame_type::ping) ++pings;
  });
  (void)reading.read();  // leaves a read pending, which answers pings
  run_until(ioc, [&] { return context->connections.load() < 2; });
  EXPECT_EQ(context->connections.load(), 1u) << "the stalled client is still connected";
  EXPECT_EQ(context->broadcaster->clients(), 1u);
  // The reader stays over several more idle periods, answering the pings that keep it alive.
  run_until(ioc, [&] { return pings >= 4; });
  EXPECT_GE(pings, 4u);
  EXPECT_EQ(context->connections.load(), 1u);
  publish_tracks(*context->broadcaster, 1, 1);
  drain(ioc);
  EXPECT_EQ(json::parse(reading.read().value())["seq"], 1u);
}

// The server end's n-th read or write fails, for every n until a whole exchange (upgrade, hello,
// a subscription, three messages) needs fewer operations. Each failure ends the session without
// the client hanging up: it leaves the broadcaster, and the connection count returns to zero.
TEST(WsSession, AnIoErrorOnAnyOperationEndsTheSessionCleanly) {
  const auto make_context = [] { return stream_context(); };
  const std::size_t completed_at = fail_each_operation_in_turn(
      make_context, [](net::io_context& ioc, const std::shared_ptr<ServerContext>& context, beast::test::fail_count& fails,
                       std::size_t n) {
        WsTestClient client(ioc, context, &fails);
        std::vector<std::string> got;
        if (client.ok()) {
          if (auto greeting = client.read()) got.push_back(*greeting);
          client.send(R"({"subscribe":["tracks"]})");
          if (auto subscribed = client.read()) got.push_back(*subscribed);
          publish_tracks(*context->broadcaster, 1, 3);
          for (auto& m : client.read_all()) got.push_back(std::move(m));
        }
        const bool completed = got.size() == 5;
        if (!completed) {
          EXPECT_EQ(context->connections.load(), 0u) << "the session outlived a failure on operation " << n;
          EXPECT_EQ(context->broadcaster->clients(), 0u) << "operation " << n;
        }
        return completed;
      });
  EXPECT_GT(completed_at, 5u) << "0: no n let the exchange complete; 1 to 5: too few failures injected";
}

}  // namespace
}  // namespace minder::api::test_support
