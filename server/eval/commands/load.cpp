// `minder-eval load`: the API under load. Starts minderd's App in this process on a sample source
// (default: the synthetic source at 640x480, 30 fps, Haar detection), measures the processing
// rate with no clients for --duration seconds, then connects --clients WebSocket clients
// subscribed to every topic including frames (one of them reads one message every --slow-ms, so
// its queue overflows), plus a REST poller (tracks and status, every 100 ms), and measures again
// for --duration seconds.
//
// Figures: messages_per_s over all clients; frame_to_message_ms_p50/p99 from the server's
// minder_frame_to_message_seconds histogram over the loaded phase (capture until the message is
// written to the client's socket, perception included, interpolated inside its bucket), and
// publish_to_message_ms_p50/p99 likewise (the API's own share); processing_fps_alone and
// _under_load from the frame counters of GET /api/v1/status; slow_client_dropped as reported to
// that client in its `dropped` messages; errors = failed connections, unexpected closes, messages
// that are not JSON or lack seq/t, binary messages without a frame header, REST answers other
// than 200; rss_mb at the end and rss_mb_max, sampled every 0.5 s of the loaded phase; config =
// the server's effective sections for source, detector, attention and every section --config
// names (GET /api/v1/config).
//
// --config JSON|FILE (as `pipeline --config`) is merged over this command's defaults (source,
// detector, attention), so a profile such as bench/fast_profile.json is measured under load;
// --source, --detector and --attention, when given, win over it.
#include <minder/eval/command.hpp>
#include <minder/eval/config_argument.hpp>
#include <minder/eval/rss.hpp>

#include <minder/server/app.hpp>
#include <minder/server/config_error.hpp>
#include <minder/server/metrics.hpp>

#include <boost/asio/connect.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <thread>

namespace {

namespace net = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using tcp = net::ip::tcp;
using nlohmann::json;
using minder::eval::rss_mb;
using minder::eval::UsageError;

struct Totals {
  std::atomic<std::uint64_t> messages{0};
  std::atomic<std::uint64_t> bytes{0};
  std::atomic<std::uint64_t> errors{0};
  std::atomic<std::uint64_t> slow_dropped{0};
  std::atomic<int> subscribed{0};
};

// One WebSocket client: subscribes to everything, then reads until told to stop, checking each
// message. A slow client waits `pause` after each message it reads.
class StreamClient : public std::enable_shared_from_this<StreamClient> {
 public:
  StreamClient(net::io_context& ioc, tcp::endpoint ep, Totals& totals, std::chrono::milliseconds pause)
      : ws_(ioc), timer_(ioc), ep_(ep), totals_(totals), pause_(pause) {}

  void start() {
    beast::get_lowest_layer(ws_).async_connect(ep_, [self = shared_from_this()](beast::error_code ec) {
      if (ec) return self->fail();
      // The slow reader gets a small receive buffer, so the kernel does not hide its slowness
      // by buffering megabytes of frames on loopback: the server's queue for it fills.
      if (self->pause_.count() > 0)
        self->ws_.next_layer().socket().set_option(net::socket_base::receive_buffer_size(4096), ec);
      self->ws_.async_handshake("127.0.0.1", "/api/v1/stream", [self](beast::error_code ec2) {
        if (ec2) return self->fail();
        self->subscribe_ = json{{"subscribe", {"tracks", "identities", "attention", "control", "devices", "events", "frames"}},
                                {"fps", 30}}
                               .dump();
        self->ws_.async_write(net::buffer(self->subscribe_), [self](beast::error_code ec3, std::size_t) {
          if (ec3) return self->fail();
          self->do_read();
        });
      });
    });
  }
  void stop() {
    net::post(ws_.get_executor(), [self = shared_from_this()] {
      self->stopping_ = true;
      self->timer_.cancel();
      self->ws_.async_close(websocket::close_code::normal, [self](beast::error_code) {});
    });
  }

 private:
  void do_read() {
    ws_.async_read(buffer_, [self = shared_from_this()](beast::error_code ec, std::size_t n) { self->on_read(ec, n); });
  }
  void on_read(beast::error_code ec, std::size_t n) {
    if (ec) {
      if (!stopping_) fail();
      return;
    }
    totals_.messages.fetch_add(1, std::memory_order_relaxed);
    totals_.bytes.fetch_add(n, std::memory_order_relaxed);
    check(ws_.got_binary());
    buffer_.consume(buffer_.size());
    if (pause_.count() == 0) return do_read();
    timer_.expires_after(pause_);
    timer_.async_wait([self = shared_from_this()](beast::error_code e) {
      if (!e && !self->stopping_) self->do_read();
    });
  }
  void check(bool binary) {
    if (binary) {
      if (!expect_binary_) totals_.errors.fetch_add(1);
      expect_binary_ = false;
      return;
    }
    if (expect_binary_) totals_.errors.fetch_add(1);  // a frame header not followed by its JPEG
    expect_binary_ = false;
    try {
      const json m = json::parse(beast::buffers_to_string(buffer_.data()));
      if (!m.contains("seq") || !m.contains("t") || !m.contains("type")) totals_.errors.fetch_add(1);
      const std::string type = m.value("type", "");
      if (type == "frame") expect_binary_ = true;
      if (type == "subscribed") ++totals_.subscribed;
      if (type == "error") totals_.errors.fetch_add(1);
      if (type == "dropped" && pause_.count() > 0) totals_.slow_dropped = m["dropped"].get<std::uint64_t>();
    } catch (const std::exception&) {
      totals_.errors.fetch_add(1);
    }
  }
  void fail() { totals_.errors.fetch_add(1); }

  websocket::stream<beast::tcp_stream> ws_;
  net::steady_timer timer_;
  tcp::endpoint ep_;
  Totals& totals_;
  std::chrono::milliseconds pause_;
  beast::flat_buffer buffer_;
  std::string subscribe_;
  bool expect_binary_ = false;
  bool stopping_ = false;
};

// A synchronous GET on a fresh connection; throws on transport errors.
http::response<http::string_body> get(tcp::endpoint ep, const std::string& target) {
  net::io_context ioc;
  beast::tcp_stream s(ioc);
  s.expires_after(std::chrono::seconds(10));
  s.connect(ep);
  http::request<http::string_body> req{http::verb::get, target, 11};
  req.set(http::field::host, "127.0.0.1");
  http::write(s, req);
  beast::flat_buffer b;
  http::response<http::string_body> res;
  http::read(s, b, res);
  return res;
}

struct Window {
  std::uint64_t processed = 0;
  std::chrono::steady_clock::time_point at;
};

Window processed_now(tcp::endpoint ep) {
  const auto res = get(ep, "/api/v1/status");
  return {json::parse(res.body())["frames"]["processed"].get<std::uint64_t>(), std::chrono::steady_clock::now()};
}

double fps_between(const Window& a, const Window& b) {
  const double s = std::chrono::duration<double>(b.at - a.at).count();
  return s > 0 ? static_cast<double>(b.processed - a.processed) / s : 0;
}

json run(const minder::eval::Args& args) {
  const long long clients = args.integer_or("clients", 64);
  const double duration = args.number_or("duration", 10);
  const auto slow_ms = std::chrono::milliseconds(args.integer_or("slow-ms", 500));
  if (clients < 1 || clients > 1000) throw UsageError("--clients must be 1 to 1000");
  if (duration <= 0) throw UsageError("--duration must be positive");
  const double warmup = args.number_or("warmup", 2);
  const json user_config = minder::eval::config_argument(args.str_or("config", ""));

  const auto dir = std::filesystem::temp_directory_path() / ("minder-load-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  minder::server::AppOptions o;
  o.data_dir = dir;
  // Layers, lowest first: the schema defaults; this command's own defaults with --config merged
  // over them (as minderd's config file); the flags given, and the listener and stream the
  // measurement needs (as minderd's command line).
  o.file_config = {{"source", {{"spec", "synthetic?width=640&height=480&fps=30"}}},
                   {"detector", {{"method", "haar"}}},
                   {"attention", {{"enabled", false}}}};
  o.file_config.merge_patch(user_config);
  o.cli_config = {{"api", {{"listen", "127.0.0.1:0"}, {"max_connections", clients + 16}}},
                  {"stream", {{"max_frame_fps", 30}}},
                  {"log_level", "warn"}};
  if (args.has("source")) o.cli_config["source"]["spec"] = args.str("source");
  if (args.has("detector")) o.cli_config["detector"]["method"] = args.str("detector");
  if (args.has("attention")) o.cli_config["attention"]["enabled"] = true;
  const json reported = o.file_config;  // its sections are echoed as the server applied them
  std::optional<minder::server::App> built;
  try {
    built.emplace(std::move(o));
  } catch (const minder::server::ConfigError& e) {
    std::filesystem::remove_all(dir);
    throw UsageError(std::string("config: ") + e.what());
  }
  minder::server::App& app = *built;
  app.start();
  std::thread server([&app] { app.run(); });
  const tcp::endpoint ep = app.endpoint();
  auto sleep_s = [](double s) { std::this_thread::sleep_for(std::chrono::duration<double>(s)); };

  std::cerr << "load: warm-up " << warmup << " s, then " << duration << " s alone, then " << duration << " s with "
            << clients << " clients\n";
  sleep_s(warmup);
  const Window alone_start = processed_now(ep);
  sleep_s(duration);
  const Window alone_end = processed_now(ep);

  Totals totals;
  net::io_context client_ioc;
  std::vector<std::shared_ptr<StreamClient>> streams;
  for (long long i = 0; i < clients; ++i) {
    streams.push_back(std::make_shared<StreamClient>(client_ioc, ep, totals, i == 0 ? slow_ms : std::chrono::milliseconds(0)));
    streams.back()->start();
  }
  auto guard = net::make_work_guard(client_ioc);
  std::thread client_thread([&client_ioc] { client_ioc.run(); });

  std::atomic<bool> polling{true};
  std::atomic<std::uint64_t> polls{0};
  std::thread poller([&] {
    while (polling) {
      for (const char* target : {"/api/v1/tracks", "/api/v1/status"}) {
        try {
          if (get(ep, target).result_int() != 200) totals.errors.fetch_add(1);
        } catch (const std::exception&) {
          totals.errors.fetch_add(1);
        }
        ++polls;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  });

  for (int i = 0; i < 100 && totals.subscribed < clients; ++i) sleep_s(0.05);  // every client subscribed
  const std::uint64_t messages_start = totals.messages;
  const auto latency_start = app.metrics().frame_to_message();
  const auto api_latency_start = app.metrics().publish_to_message();
  const Window loaded_start = processed_now(ep);
  double rss_max = rss_mb();
  for (double t = 0; t < duration; t += 0.5) {
    sleep_s(0.5);
    rss_max = std::max(rss_max, rss_mb());
  }
  const Window loaded_end = processed_now(ep);
  const auto latency_end = app.metrics().frame_to_message();
  const auto api_latency_end = app.metrics().publish_to_message();
  const std::uint64_t messages = totals.messages - messages_start;
  const std::uint64_t errors_under_load = totals.errors;  // before the clients are closed
  const double loaded_s = std::chrono::duration<double>(loaded_end.at - loaded_start.at).count();
  const double rss_end = rss_mb();
  const json status = json::parse(get(ep, "/api/v1/status").body());
  const json effective = json::parse(get(ep, "/api/v1/config").body());
  json applied = json::object();
  for (const auto& [key, value] : reported.items()) applied[key] = effective.value(key, json());

  polling = false;
  poller.join();
  for (auto& s : streams) s->stop();
  guard.reset();
  sleep_s(0.3);
  client_ioc.stop();
  client_thread.join();
  app.stop();
  server.join();
  std::filesystem::remove_all(dir);

  auto ms = [](std::optional<double> s) { return s ? json(std::round(*s * 1e5) / 100.0) : json(nullptr); };
  const double alone = fps_between(alone_start, alone_end), loaded = fps_between(loaded_start, loaded_end);
  return {{"clients", clients},
          {"duration_s", duration},
          {"messages_per_s", std::round(static_cast<double>(messages) / loaded_s)},
          {"frame_to_message_ms_p50", ms(minder::server::histogram_quantile(latency_start, latency_end, 0.50))},
          {"frame_to_message_ms_p99", ms(minder::server::histogram_quantile(latency_start, latency_end, 0.99))},
          {"frame_to_message_samples", latency_end.count - latency_start.count},
          {"publish_to_message_ms_p50", ms(minder::server::histogram_quantile(api_latency_start, api_latency_end, 0.50))},
          {"publish_to_message_ms_p99", ms(minder::server::histogram_quantile(api_latency_start, api_latency_end, 0.99))},
          {"processing_fps_alone", std::round(alone * 100) / 100},
          {"processing_fps_under_load", std::round(loaded * 100) / 100},
          {"processing_fps_ratio", alone > 0 ? std::round(loaded / alone * 1000) / 1000 : 0.0},
          {"slow_client_dropped", totals.slow_dropped.load()},
          {"server_dropped_total", status["stream"]["dropped"]},
          {"rest_polls", polls.load()},
          {"errors", errors_under_load},
          {"errors_at_shutdown", totals.errors.load() - errors_under_load},
          {"rss_mb", std::round(rss_end * 10) / 10},
          {"rss_mb_max", std::round(rss_max * 10) / 10},
          {"config", applied}};
}

const minder::eval::Registration kLoad{{
    "load",
    "[--clients N] [--duration S] [--slow-ms MS] [--source SPEC] [--detector METHOD] [--warmup S] [--attention] "
    "[--config JSON|FILE]",
    {"clients", "duration", "slow-ms", "source", "detector", "warmup", "config"},
    {"attention"},
    run,
}};

}  // namespace
