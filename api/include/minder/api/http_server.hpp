// The HTTP + WebSocket server: a listener accepting on one endpoint and a session per
// connection (Beast example/advanced/server pattern). Requests go to the Router; an upgrade on
// /api/v1/stream becomes a WebSocket session registered with the Broadcaster.
//
// Thread-safety: construct and start() on any thread; the sessions run on strands of the given
// io_context. set_policy(), stop() and the getters are thread-safe.
#pragma once

#include <minder/api/broadcaster.hpp>
#include <minder/api/rate_limiter.hpp>
#include <minder/api/router.hpp>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>

#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace minder::api {

// Limits and options that may change while the server runs (config PATCH).
struct ServerPolicy {
  std::size_t max_body_bytes = 8 * 1024 * 1024;
  std::size_t max_header_bytes = 16 * 1024;
  std::size_t max_connections = 256;
  std::size_t ws_queue_limit = 64;
  std::size_t ws_send_buffer_bytes = 128 * 1024;  // SO_SNDBUF of WebSocket sockets
  std::size_t ws_max_message_bytes = 64 * 1024;
  std::size_t max_json_depth = 32;
  RateLimit rate_limit{100, 200};
  std::chrono::milliseconds ws_idle_timeout{15000};
  double max_frame_fps = 15.0;
  std::vector<std::string> cors_origins;
  std::vector<std::string> allowed_hosts;  // Host names besides loopback and the connection's address

  bool operator==(const ServerPolicy&) const = default;
};

// One answered HTTP request (or accepted WebSocket upgrade, status 101). `path` is the decoded
// path without the query, which may carry ?access_token=.
struct AnsweredRequest {
  http::verb method = http::verb::get;
  std::string route;  // the route pattern, or "other"
  std::string path;
  Caller caller;
  unsigned status = 0;
  double ms = 0.0;
};
// Called once per answered request, on the session's thread.
using RequestObserver = std::function<void(const AnsweredRequest&)>;
// Called when a telemetry message has been written to a client's socket: the milliseconds since
// its frame was captured (frame-to-message latency: perception, publishing and queueing in the
// session) and since it was published (the API's own share).
using DeliveryObserver = std::function<void(double since_capture_ms, double since_publish_ms)>;

struct ServerObservers {
  RequestObserver request;
  DeliveryObserver delivered;
};

// Shared by the listener and every session. Internal plumbing, exposed for the session classes.
struct ServerContext {
  std::shared_ptr<const Router> router;
  std::shared_ptr<Broadcaster> broadcaster;
  std::function<std::string()> hello;  // the WebSocket hello message, built per connection
  ServerObservers observers;
  RateLimiter rate_limiter;
  std::atomic<std::size_t> connections{0};
  std::atomic<std::uint64_t> refused_connections{0};
  std::atomic<std::uint64_t> rate_limited{0};

  [[nodiscard]] ServerPolicy policy() const {
    std::lock_guard lock(mutex);
    return policy_;
  }
  void set_policy(ServerPolicy p) {
    std::lock_guard lock(mutex);
    policy_ = std::move(p);
  }

 private:
  mutable std::mutex mutex;
  ServerPolicy policy_;
};

class HttpServer {
 public:
  // Binds at once: throws boost::system::system_error when the endpoint cannot be bound.
  HttpServer(boost::asio::io_context& ioc, const boost::asio::ip::tcp::endpoint& endpoint,
             std::shared_ptr<const Router> router, std::shared_ptr<Broadcaster> broadcaster,
             ServerPolicy policy, std::function<std::string()> hello, ServerObservers observers = {});
  ~HttpServer();
  HttpServer(const HttpServer&) = delete;
  HttpServer& operator=(const HttpServer&) = delete;

  void start();
  // Stops accepting and closes every WebSocket session; HTTP sessions end after their reply.
  void stop();
  [[nodiscard]] boost::asio::ip::tcp::endpoint local_endpoint() const;
  void set_policy(ServerPolicy p) { context_->set_policy(std::move(p)); }
  [[nodiscard]] std::size_t connections() const { return context_->connections.load(); }
  [[nodiscard]] std::uint64_t refused_connections() const { return context_->refused_connections.load(); }
  [[nodiscard]] std::uint64_t rate_limited() const { return context_->rate_limited.load(); }

 private:
  class Listener;
  std::shared_ptr<ServerContext> context_;
  std::shared_ptr<Listener> listener_;
};

// Parses "HOST:PORT" / "[v6]:PORT". Throws std::invalid_argument naming the problem.
[[nodiscard]] boost::asio::ip::tcp::endpoint parse_endpoint(const std::string& host_port);
[[nodiscard]] bool is_loopback(const boost::asio::ip::address& a);

}  // namespace minder::api
