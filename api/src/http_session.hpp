// Internal: one HTTP connection. Reads a request, dispatches it, writes the reply, repeats while
// keep-alive; an upgrade on /api/v1/stream hands the socket to a WsSession.
#pragma once

#include <minder/api/http_server.hpp>

#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>

#include <chrono>
#include <memory>
#include <optional>

namespace minder::api {

class HttpSession : public std::enable_shared_from_this<HttpSession> {
 public:
  HttpSession(boost::asio::ip::tcp::socket&& socket, std::shared_ptr<ServerContext> context);
  ~HttpSession();
  void run();
  // Answers the first request with 503 and closes: the server is at its connection limit.
  void refuse();

 private:
  using Parser = boost::beast::http::request_parser<boost::beast::http::string_body>;
  void do_read();
  void on_read(boost::beast::error_code ec, std::size_t bytes);
  void handle(boost::beast::http::request<boost::beast::http::string_body>&& req);
  void send(Response r, bool keep_alive);
  void on_write(bool keep_alive, boost::beast::error_code ec, std::size_t bytes);
  void add_cors(Response& r) const;
  // 421 for a Host that does not name this server, 403 for a foreign Origin; nullopt = fine.
  [[nodiscard]] std::optional<Response> misdirected(const boost::beast::http::request<boost::beast::http::string_body>& req,
                                                    const ServerPolicy& policy);

  boost::beast::tcp_stream stream_;
  boost::beast::flat_buffer buffer_;
  std::shared_ptr<ServerContext> context_;
  std::optional<Parser> parser_;
  std::shared_ptr<boost::beast::http::response<boost::beast::http::string_body>> response_;
  bool refused_ = false;
  bool counted_ = false;
  std::string origin_;
  std::string route_;
  std::string path_;
  Caller caller_;
  http::verb method_ = http::verb::get;
  std::chrono::steady_clock::time_point started_;
};

}  // namespace minder::api
