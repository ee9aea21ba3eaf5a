// The API's sessions over Beast's test::stream, driven on one thread: no socket, no listener.
//
// A test::stream pair is a pipe: a write copies into the peer's input at once (there is no back
// pressure) and completes by a post, a read completes when the peer has written or closed. So with
// one thread, drain() runs everything that is ready and returns when the sessions wait for their
// peer, and a burst queued before drain() reaches a session before any of its writes complete.
// A beast::test::fail_count(n) given to the server end fails that end's n-th operation (reads,
// writes and the WebSocket teardown counted together, from 1) and every later one with
// beast::test::error::test_failure.
// Lifetimes: the fail_count and the io_context outlive every stream made on them.
#pragma once

#include "http_session.hpp"
#include "ws_session.hpp"

#include <boost/asio/io_context.hpp>
#include <boost/beast/_experimental/test/stream.hpp>

#include <gtest/gtest.h>

#include <functional>
#include <vector>

// Inside minder::api, whose session headers bring Beast, the Router, the Broadcaster and the
// aliases beast, net, websocket and http.
namespace minder::api::test_support {

using TestStream = beast::test::stream;

// Runs every ready handler; afterwards each session waits for its peer or a timer.
inline void drain(net::io_context& ioc) {
  ioc.restart();
  ioc.poll();
}

// Runs handlers, timers included, until `done()` or until `cap` has passed (a guard against a
// hang, not a measurement).
inline void run_until(net::io_context& ioc, const std::function<bool()>& done,
                      std::chrono::milliseconds cap = std::chrono::seconds(10)) {
  const auto give_up = std::chrono::steady_clock::now() + cap;
  while (!done() && std::chrono::steady_clock::now() < give_up) {
    ioc.restart();
    ioc.run_one_for(std::chrono::milliseconds(5));
  }
}

// The state a listener would share with its sessions: the router, a fresh broadcaster, a policy.
inline std::shared_ptr<ServerContext> session_context(std::shared_ptr<const Router> router,
                                                           ServerPolicy policy = {}) {
  auto context = std::make_shared<ServerContext>();
  context->router = std::move(router);
  context->broadcaster = std::make_shared<Broadcaster>();
  context->hello = [] { return std::string(R"({"type":"hello"})"); };
  context->set_policy(std::move(policy));
  return context;
}

// Starts an HttpSession on the server end of a new pair (failing as `fails` says, shaped by
// `configure`, e.g. read_size/write_size for a slow link) and returns the client end.
inline TestStream open_http_session(net::io_context& ioc, const std::shared_ptr<ServerContext>& context,
                                    beast::test::fail_count* fails = nullptr,
                                    const std::function<void(TestStream&)>& configure = {}) {
  TestStream server = fails ? TestStream(ioc, *fails) : TestStream(ioc);
  if (configure) configure(server);
  TestStream client(ioc);
  client.connect(server);
  const auto loopback = net::ip::make_address("127.0.0.1");
  std::make_shared<HttpSession<TestStream>>(std::move(server), ConnectionEnds{loopback, loopback}, context)
      ->run();
  return client;
}

// One HTTP exchange step: the response the client end has received, or nullopt when none is
// complete after drain() (or the stream ended first).
inline std::optional<http::response<http::string_body>> read_response(net::io_context& ioc, TestStream& client,
                                                                      beast::flat_buffer& buffer) {
  http::response<http::string_body> res;
  bool done = false;
  beast::error_code result;
  http::async_read(client, buffer, res, [&](beast::error_code ec, std::size_t) {
    done = true;
    result = ec;
  });
  drain(ioc);
  if (!done) {
    client.close();  // ends the pending read, so its handler never outlives this frame
    drain(ioc);
    return std::nullopt;
  }
  if (result) return std::nullopt;
  return res;
}

inline std::string get_request(const std::string& target, bool keep_alive = true) {
  return "GET " + target + " HTTP/1.1\r\nHost: 127.0.0.1\r\n" + (keep_alive ? "" : "Connection: close\r\n") + "\r\n";
}

// Runs `attempt(ioc, context, fails, n)` with the server end failing its n-th operation, for
// n = 1, 2, … until an attempt completes its whole exchange (returns true); each attempt gets a
// fresh io_context and a context from `make_context`. Once an attempt has returned (its client
// gone), no session may be left. Returns the n that completed, 0 when none did.
using Attempt = std::function<bool(net::io_context&, const std::shared_ptr<ServerContext>&, beast::test::fail_count&,
                                   std::size_t n)>;
inline std::size_t fail_each_operation_in_turn(const std::function<std::shared_ptr<ServerContext>()>& make_context,
                                              const Attempt& attempt, std::size_t max_n = 200) {
  for (std::size_t n = 1; n <= max_n; ++n) {
    beast::test::fail_count fails(n);
    net::io_context ioc;
    const auto context = make_context();
    const bool completed = attempt(ioc, context, fails, n);
    drain(ioc);
    EXPECT_EQ(context->connections.load(), 0u) << "a session outlived its client, failing operation " << n;
    if (completed) return n;
  }
  return 0;
}

// A WebSocket client on a test stream, its operations completed by drain().
class WsTestClient {
 public:
  // Upgrades on /api/v1/stream through an HttpSession; ok() tells whether the handshake worked.
  WsTestClient(net::io_context& ioc, const std::shared_ptr<ServerContext>& context,
               beast::test::fail_count* fails = nullptr, const std::function<void(TestStream&)>& configure = {})
      : ioc_(ioc), ws_(open_http_session(ioc, context, fails, configure)) {
    ws_.async_handshake("127.0.0.1", "/api/v1/stream", [this](beast::error_code ec) {
      handshake_done_ = true;
      handshake_ec_ = ec;
    });
    drain(ioc_);
  }
  ~WsTestClient() {
    if (reading_) {
      beast::get_lowest_layer(ws_).close();
      drain(ioc_);
    }
  }
  WsTestClient(const WsTestClient&) = delete;
  WsTestClient& operator=(const WsTestClient&) = delete;

  [[nodiscard]] bool ok() const { return handshake_done_ && !handshake_ec_; }

  struct Message {
    std::string data;
    bool binary = false;
  };

  // The next message, or nullopt when none is complete after drain(); error() then tells
  // whether the stream ended (and how).
  std::optional<Message> read_message() {
    if (!reading_) {
      reading_ = true;
      ws_.async_read(buffer_, [this](beast::error_code ec, std::size_t) {
        reading_ = false;
        read_ec_ = ec;
        if (!ec) {
          messages_.push_back({beast::buffers_to_string(buffer_.data()), ws_.got_binary()});
          buffer_.consume(buffer_.size());
        }
      });
    }
    drain(ioc_);
    if (messages_.empty()) return std::nullopt;
    Message m = std::move(messages_.front());
    messages_.erase(messages_.begin());
    return m;
  }

  std::optional<std::string> read() {
    auto m = read_message();
    if (!m) return std::nullopt;
    return std::move(m->data);
  }

  // Every message that arrives until nothing more is ready.
  std::vector<std::string> read_all() {
    std::vector<std::string> out;
    while (auto m = read()) out.push_back(std::move(*m));
    return out;
  }

  // Sends one text message and drains; send_error() tells how the write ended.
  void send(std::string text) {
    outgoing_ = std::move(text);
    ws_.async_write(net::buffer(outgoing_), [this](beast::error_code ec, std::size_t) { send_ec_ = ec; });
    drain(ioc_);
  }

  [[nodiscard]] beast::error_code error() const { return read_ec_; }
  [[nodiscard]] beast::error_code send_error() const { return send_ec_; }
  [[nodiscard]] bool reading() const { return reading_; }
  websocket::stream<TestStream>& stream() { return ws_; }

 private:
  net::io_context& ioc_;
  websocket::stream<TestStream> ws_;
  beast::flat_buffer buffer_;
  std::vector<Message> messages_;
  std::string outgoing_;
  bool handshake_done_ = false;
  bool reading_ = false;
  beast::error_code handshake_ec_;
  beast::error_code read_ec_;
  beast::error_code send_ec_;
};

}  // namespace minder::api::test_support
