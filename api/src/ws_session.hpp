// Internal: one WebSocket client of /api/v1/stream.
//
// Invariants (all on the session's strand): the queue is non-empty iff a write is in flight,
// and its front is the message being written; at most `ws_queue_limit` messages are queued,
// telemetry beyond that is dropped oldest first and counted; replies to the client's own
// messages are never dropped.
#pragma once

#include <minder/api/broadcaster.hpp>
#include <minder/api/http_server.hpp>

#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>

#include <deque>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <utility>

namespace minder::api {

class WsSession : public std::enable_shared_from_this<WsSession> {
 public:
  WsSession(boost::beast::tcp_stream&& stream, std::shared_ptr<ServerContext> context);
  ~WsSession();

  void run(boost::beast::http::request<boost::beast::http::string_body> upgrade);
  // Any thread.
  void deliver(const StreamMessage& m);
  void close();
  [[nodiscard]] double frame_fps() const { return frame_fps_.load(); }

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

  boost::beast::websocket::stream<boost::beast::tcp_stream> ws_;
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

}  // namespace minder::api
