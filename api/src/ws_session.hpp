// Internal: one WebSocket client of /api/v1/stream, over any byte stream `NextLayer` (the server's
// beast::tcp_stream; Beast's test::stream in the unit tests).
//
// Invariants (all on the session's strand): the queue is non-empty iff a write is in flight,
// and its front is the message being written. A message that finds `ws_queue_limit` messages
// queued makes room by dropping the oldest telemetry not in flight (or is itself dropped when it
// is telemetry and there is none); every drop is counted, here and in Broadcaster::dropped_total(),
// and one `dropped` report is queued, its count made when it is written. Replies to the client's
// own messages and the report are never dropped, so they may take the queue past the limit.
// Any read or write error ends the session: it leaves the broadcaster and is destroyed when its
// last handler returns.
#pragma once

#include "subscribe_message.hpp"
#include "transport.hpp"

#include <minder/api/broadcaster.hpp>
#include <minder/api/http_server.hpp>

#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>

#include <deque>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <utility>

namespace minder::api {

namespace beast = boost::beast;
namespace websocket = beast::websocket;
namespace net = boost::asio;

template <class NextLayer>
class WsSession final : public StreamClient, public std::enable_shared_from_this<WsSession<NextLayer>> {
 public:
  WsSession(NextLayer&& stream, std::shared_ptr<ServerContext> context);
  ~WsSession();

  void run(boost::beast::http::request<boost::beast::http::string_body> upgrade);
  // Any thread.
  void deliver(const StreamMessage& m) override;
  void close() override;
  [[nodiscard]] double frame_fps() const override { return frame_fps_.load(); }

 private:
  struct Outgoing {
    std::shared_ptr<const std::string> text;
    std::shared_ptr<const std::string> binary;  // written after text (frames)
    bool droppable = true;
    bool is_drop_report = false;
    // Telemetry: when its frame was captured and when it was published.
    std::optional<std::pair<std::chrono::steady_clock::time_point, std::chrono::steady_clock::time_point>> stamps;
  };

  void on_accept(boost::beast::error_code ec);
  void do_read();
  void on_read(boost::beast::error_code ec, std::size_t bytes);
  void handle_client_message(const std::string& text);
  void enqueue(Outgoing m);
  void do_write();
  void on_write(boost::beast::error_code ec, std::size_t bytes);
  void reply(std::string json_text);
  // {"type":"error","seq","t","error":{"code","message","field"}} — never dropped.
  void reply_error(const std::string& code, const std::string& message, const char* field = nullptr);
  void fail(boost::beast::error_code ec, const char* what);
  using std::enable_shared_from_this<WsSession<NextLayer>>::shared_from_this;

  boost::beast::websocket::stream<NextLayer> ws_;
  std::shared_ptr<ServerContext> context_;
  ServerPolicy policy_;
  boost::beast::flat_buffer buffer_;
  std::deque<Outgoing> queue_;
  bool writing_binary_part_ = false;
  bool accepted_ = false;
  bool closing_ = false;
  std::set<std::string> topics_;
  std::atomic<double> frame_fps_{0.0};
  double last_frame_t_ = -1e300;
  std::uint64_t dropped_ = 0;
  bool drop_report_queued_ = false;
  std::uint64_t last_seq_ = 0;
  double last_t_ = 0.0;
};

template <class NextLayer>
WsSession<NextLayer>::WsSession(NextLayer&& stream, std::shared_ptr<ServerContext> context)
    : ws_(std::move(stream)), context_(std::move(context)), policy_(context_->policy()) {
  ++context_->connections;
  // Text topics by default; frames only for clients that ask (they cost bandwidth).
  for (const auto& t : stream_topics())
    if (t != "frames") topics_.insert(t);
}

template <class NextLayer>
WsSession<NextLayer>::~WsSession() {
  --context_->connections;
  context_->broadcaster->leave(this);
}

template <class NextLayer>
void WsSession<NextLayer>::run(beast::http::request<beast::http::string_body> upgrade) {
  transport::expires_never(beast::get_lowest_layer(ws_));
  websocket::stream_base::timeout timeouts{};
  timeouts.handshake_timeout = std::chrono::seconds(10);
  // A client that neither reads nor answers pings for this long is closed: it cannot hold
  // memory or a strand hostage.
  timeouts.idle_timeout = policy_.ws_idle_timeout;
  timeouts.keep_alive_pings = true;
  ws_.set_option(timeouts);
  // The kernel's share of a slow client's backlog stays small, so the bounded queue below, not
  // an autotuned multi-megabyte socket buffer, decides what the client misses.
  transport::set_send_buffer(beast::get_lowest_layer(ws_), policy_.ws_send_buffer_bytes);
  ws_.read_message_max(policy_.ws_max_message_bytes);
  ws_.set_option(websocket::stream_base::decorator([](websocket::response_type& res) {
    res.set(beast::http::field::server, "minderd");
  }));
  ws_.async_accept(upgrade, beast::bind_front_handler(&WsSession<NextLayer>::on_accept, shared_from_this()));
}

template <class NextLayer>
void WsSession<NextLayer>::on_accept(beast::error_code ec) {
  if (ec) return fail(ec, "accept");
  accepted_ = true;
  context_->broadcaster->join(shared_from_this());
  reply(context_->hello ? context_->hello() : R"({"type":"hello"})");
  do_read();
}

template <class NextLayer>
void WsSession<NextLayer>::do_read() {
  ws_.async_read(buffer_, beast::bind_front_handler(&WsSession<NextLayer>::on_read, shared_from_this()));
}

template <class NextLayer>
void WsSession<NextLayer>::on_read(beast::error_code ec, std::size_t) {
  // A message over api.ws_max_message_bytes: Beast has already failed the connection with close
  // code 1009 (message too big), the protocol's own error for it, so there is nobody to answer.
  if (ec) return fail(ec, "read");
  const std::string text = beast::buffers_to_string(buffer_.data());
  buffer_.consume(buffer_.size());
  handle_client_message(text);
  do_read();
}

template <class NextLayer>
void WsSession<NextLayer>::handle_client_message(const std::string& text) {
  auto parsed = parse_subscribe(text, policy_.max_frame_fps);
  if (const auto* e = std::get_if<SubscribeError>(&parsed))
    return reply_error(e->code, e->message, e->field.empty() ? nullptr : e->field.c_str());
  auto& s = std::get<Subscription>(parsed);
  topics_ = std::move(s.topics);
  frame_fps_.store(s.frame_fps);
  reply(nlohmann::json{{"type", "subscribed"},
                       {"seq", last_seq_},
                       {"t", last_t_},
                       {"topics", topics_},
                       {"fps", frame_fps_.load()}}
            .dump());
}

template <class NextLayer>
void WsSession<NextLayer>::deliver(const StreamMessage& m) {
  net::post(ws_.get_executor(), [self = shared_from_this(), m] {
    if (!self->accepted_ || self->closing_ || !self->topics_.count(m.topic)) return;
    if (m.topic == "frames") {
      // Per-client pacing: a client asking for 2 fps gets every frame that is at least
      // 1/2 s after the last one it got.
      const double fps = self->frame_fps_.load();
      if (fps <= 0 || m.t - self->last_frame_t_ < 1.0 / fps - 1e-6) return;
      self->last_frame_t_ = m.t;
    }
    self->last_seq_ = m.seq;
    self->last_t_ = m.t;
    self->enqueue({m.text, m.binary, true, false, std::make_pair(m.captured, m.published)});
  });
}

template <class NextLayer>
void WsSession<NextLayer>::reply_error(const std::string& code, const std::string& message, const char* field) {
  nlohmann::json e = {{"code", code}, {"message", message}};
  if (field) e["field"] = field;
  reply(nlohmann::json{{"type", "error"}, {"seq", last_seq_}, {"t", last_t_}, {"error", e}}.dump());
}

template <class NextLayer>
void WsSession<NextLayer>::reply(std::string json_text) {
  enqueue({std::make_shared<const std::string>(std::move(json_text)), nullptr, false, false, std::nullopt});
}

template <class NextLayer>
void WsSession<NextLayer>::enqueue(Outgoing m) {
  if (queue_.size() >= policy_.ws_queue_limit) {
    // Drop the oldest droppable message that is not being written (the front is in flight).
    auto victim = std::find_if(queue_.begin() + 1, queue_.end(), [](const Outgoing& o) { return o.droppable; });
    if (victim != queue_.end()) {
      queue_.erase(victim);
      ++dropped_;
      context_->broadcaster->count_drop();
      if (!drop_report_queued_) {
        drop_report_queued_ = true;
        // Its text is made when it is written (do_write), so it counts every drop until then.
        queue_.push_back({nullptr, nullptr, false, true, std::nullopt});
      }
    } else if (m.droppable) {
      ++dropped_;
      context_->broadcaster->count_drop();
      return;
    }
  }
  queue_.push_back(std::move(m));
  if (queue_.size() == 1) do_write();
}

template <class NextLayer>
void WsSession<NextLayer>::do_write() {
  Outgoing& front = queue_.front();
  if (front.is_drop_report)
    front.text = std::make_shared<const std::string>(
        nlohmann::json{{"type", "dropped"}, {"seq", last_seq_}, {"t", last_t_}, {"dropped", dropped_}}.dump());
  const bool binary_part = writing_binary_part_;
  ws_.binary(binary_part);
  const auto& data = binary_part ? front.binary : front.text;
  ws_.async_write(net::buffer(*data), beast::bind_front_handler(&WsSession<NextLayer>::on_write, shared_from_this()));
}

template <class NextLayer>
void WsSession<NextLayer>::on_write(beast::error_code ec, std::size_t) {
  if (ec) return fail(ec, "write");
  if (!writing_binary_part_ && queue_.front().binary) {
    writing_binary_part_ = true;  // the frame's JPEG follows its header, never interleaved
    return do_write();
  }
  writing_binary_part_ = false;
  if (queue_.front().is_drop_report) drop_report_queued_ = false;
  if (const auto& stamps = queue_.front().stamps; stamps && context_->observers.delivered) {
    const auto now = std::chrono::steady_clock::now();
    using Ms = std::chrono::duration<double, std::milli>;
    context_->observers.delivered(Ms(now - stamps->first).count(), Ms(now - stamps->second).count());
  }
  queue_.pop_front();
  if (!queue_.empty()) return do_write();
  if (closing_) close();
}

template <class NextLayer>
void WsSession<NextLayer>::close() {
  net::post(ws_.get_executor(), [self = shared_from_this()] {
    self->closing_ = true;
    if (!self->accepted_ || !self->queue_.empty()) return;  // on_write closes once drained
    self->accepted_ = false;
    self->ws_.async_close(websocket::close_code::going_away, [self](beast::error_code) {});
  });
}

template <class NextLayer>
void WsSession<NextLayer>::fail(beast::error_code, const char*) {
  // Closed, reset or timed out: the session ends when the last handler lets go of it. Closing the
  // transport completes the other pending operation too (a read outlives a failed write), so a
  // broken session does not hold a connection slot until the client hangs up.
  closing_ = true;
  accepted_ = false;
  context_->broadcaster->leave(this);
  beast::close_socket(beast::get_lowest_layer(ws_));
}

extern template class WsSession<boost::beast::tcp_stream>;

}  // namespace minder::api
