#include <minder/eval/load/stream_client.hpp>

#include <boost/asio/steady_timer.hpp>
#include <boost/asio/strand.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>

#include <nlohmann/json.hpp>

#include <iostream>
#include <optional>

namespace minder::eval::load {

namespace net = boost::asio;
namespace beast = boost::beast;
namespace websocket = beast::websocket;
using tcp = net::ip::tcp;

class StreamClient::Session : public std::enable_shared_from_this<Session> {
 public:
  Session(net::io_context& ioc, tcp::endpoint ep, StreamTotals& totals, std::chrono::milliseconds pause, double frame_fps)
      : strand_(net::make_strand(ioc)), timer_(strand_), ep_(ep), totals_(totals), pause_(pause), frame_fps_(frame_fps) {}

  void start() { net::post(strand_, [self = shared_from_this()] { self->do_connect(); }); }
  void stop() {
    net::post(strand_, [self = shared_from_this()] {
      self->stopping_ = true;
      self->timer_.cancel();
      self->closing_ = self->ws_.has_value();
      if (self->ws_) self->ws_->async_close(websocket::close_code::normal, [self](beast::error_code) {});
    });
  }

 private:
  [[nodiscard]] bool slow() const { return pause_.count() > 0; }

  void do_connect() {
    if (stopping_) return;
    ws_.emplace(strand_);
    expect_binary_ = false;
    last_dropped_ = 0;
    buffer_.consume(buffer_.size());
    beast::get_lowest_layer(*ws_).expires_after(std::chrono::seconds(30));
    beast::get_lowest_layer(*ws_).async_connect(ep_, [self = shared_from_this()](beast::error_code ec) {
      if (ec) return self->on_connect_failure();
      // The slow reader's small receive buffer keeps the kernel from hiding its slowness by
      // buffering megabytes of frames on loopback.
      if (self->slow()) self->ws_->next_layer().socket().set_option(net::socket_base::receive_buffer_size(4096), ec);
      beast::get_lowest_layer(*self->ws_).expires_never();
      self->ws_->async_handshake("127.0.0.1", "/api/v1/stream", [self](beast::error_code ec2) {
        if (ec2) return self->on_connect_failure();
        self->subscribe_ = nlohmann::json{{"subscribe", {"tracks", "identities", "attention", "control", "devices", "events",
                                                         "frames"}},
                                          {"fps", self->frame_fps_}}
                               .dump();
        self->ws_->async_write(net::buffer(self->subscribe_), [self](beast::error_code ec3, std::size_t) {
          if (ec3) return self->on_lost(ec3);
          self->do_read();
        });
      });
    });
  }
  void on_connect_failure() {
    if (stopping_) return;
    totals_.connect_failures.fetch_add(1);
    reconnect_later();
  }
  void on_lost(beast::error_code ec) {
    if (stopping_) return;
    const auto n = (slow() ? totals_.slow_reader_closes : totals_.unexpected_disconnects).fetch_add(1);
    if (!slow() && n < 3) std::cerr << "load: a reader lost its connection: " << ec.message() << "\n";
    reconnect_later();
  }
  void reconnect_later() {
    timer_.expires_after(std::chrono::milliseconds(200));
    timer_.async_wait([self = shared_from_this()](beast::error_code ec) {
      if (!ec) self->do_connect();
    });
  }

  void do_read() {
    ws_->async_read(buffer_, [self = shared_from_this()](beast::error_code ec, std::size_t n) { self->on_read(ec, n); });
  }
  void on_read(beast::error_code ec, std::size_t n) {
    if (ec) return on_lost(ec);
    totals_.messages.fetch_add(1, std::memory_order_relaxed);
    totals_.bytes.fetch_add(n, std::memory_order_relaxed);
    // Once this client has sent its close frame, Beast's close operation reads and discards what
    // the server still sends while the read waits, so the messages read then need not be whole
    // pairs of header and JPEG: they are counted, not checked.
    if (!closing_) check(ws_->got_binary());
    buffer_.consume(buffer_.size());
    if (!slow()) return do_read();
    timer_.expires_after(pause_);
    timer_.async_wait([self = shared_from_this()](beast::error_code e) {
      if (!e && !self->stopping_) self->do_read();
    });
  }
  void check(bool binary) {
    const bool expected_binary = std::exchange(expect_binary_, false);
    if (binary || expected_binary) {
      if (binary != expected_binary)
        bad(binary ? "a binary message without a frame header (after " + last_type_ + ")" : "a frame header without its JPEG");
      if (binary) {
        last_type_ = "binary";
        return;
      }
    }
    const auto m = nlohmann::json::parse(beast::buffers_to_string(buffer_.data()), nullptr, false);
    if (!m.is_object() || !m.contains("seq") || !m.contains("t") || !m.contains("type") || !m["type"].is_string()) {
      bad("not JSON with seq, t and type: " + beast::buffers_to_string(buffer_.data()).substr(0, 120));
      return;
    }
    const std::string type = m["type"];
    last_type_ = type + " seq " + m["seq"].dump();
    if (type == "frame") expect_binary_ = true;
    else if (type == "subscribed") ++totals_.subscribed;
    else if (type == "error") totals_.error_messages.fetch_add(1);
    else if (type == "dropped" && m.value("dropped", std::uint64_t{0}) >= last_dropped_) {
      const std::uint64_t now = m.value("dropped", std::uint64_t{0});
      totals_.dropped_reported.fetch_add(now - last_dropped_);
      last_dropped_ = now;
    }
  }

  void bad(const std::string& what) {
    if (totals_.bad_messages.fetch_add(1) < 3) std::cerr << "load: " << what << "\n";
  }

  net::strand<net::io_context::executor_type> strand_;
  std::optional<websocket::stream<beast::tcp_stream>> ws_;
  net::steady_timer timer_;
  tcp::endpoint ep_;
  StreamTotals& totals_;
  std::chrono::milliseconds pause_;
  double frame_fps_;
  beast::flat_buffer buffer_;
  std::string subscribe_;
  std::string last_type_;
  std::uint64_t last_dropped_ = 0;  // this connection's cumulative count, as last reported
  bool expect_binary_ = false;
  bool stopping_ = false;
  bool closing_ = false;  // this client's close frame is sent: what is read is no longer checked
};

StreamClient::StreamClient(net::io_context& ioc, tcp::endpoint ep, StreamTotals& totals, std::chrono::milliseconds pause,
                           double frame_fps)
    : session_(std::make_shared<Session>(ioc, ep, totals, pause, frame_fps)) {}
StreamClient::~StreamClient() = default;
void StreamClient::start() { session_->start(); }
void StreamClient::stop() { session_->stop(); }

}  // namespace minder::eval::load
