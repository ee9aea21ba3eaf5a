// Internal: one HTTP connection over any byte stream `Stream` (the server's beast::tcp_stream;
// Beast's test::stream in the unit tests). Reads a request, dispatches it, writes the reply,
// repeats while keep-alive; an upgrade on /api/v1/stream hands the stream to a WsSession.
// Every read and write has a 30 s deadline where the stream has a timer (transport.hpp). Any I/O
// error, a timeout or the client's EOF ends the session; it is destroyed when its last handler
// returns, and ServerContext::connections counts it while it lives.
#pragma once

#include "request_from_http.hpp"
#include "transport.hpp"
#include "ws_session.hpp"

#include <minder/api/host_check.hpp>
#include <minder/api/http_server.hpp>

#include <boost/asio/dispatch.hpp>
#include <boost/asio/ip/address.hpp>
#include <boost/asio/post.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket/rfc6455.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <optional>
#include <sstream>

namespace minder::api {

namespace beast = boost::beast;
namespace net = boost::asio;

// The addresses of a connection's two ends, read from the socket when it is accepted: the client
// is rate-limited by its address, and the local one names this server in the Host check.
struct ConnectionEnds {
  boost::asio::ip::address client;
  boost::asio::ip::address local;
};

template <class Stream>
class HttpSession : public std::enable_shared_from_this<HttpSession<Stream>> {
 public:
  HttpSession(Stream&& stream, ConnectionEnds ends, std::shared_ptr<ServerContext> context);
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
                                                    const ServerPolicy& policy) const;

  using std::enable_shared_from_this<HttpSession<Stream>>::shared_from_this;

  Stream stream_;
  ConnectionEnds ends_;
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

template <class Stream>
HttpSession<Stream>::HttpSession(Stream&& stream, ConnectionEnds ends, std::shared_ptr<ServerContext> context)
    : stream_(std::move(stream)), ends_(std::move(ends)), context_(std::move(context)) {}

template <class Stream>
HttpSession<Stream>::~HttpSession() {
  if (counted_) --context_->connections;
}

template <class Stream>
void HttpSession<Stream>::run() {
  ++context_->connections;
  counted_ = true;
  net::dispatch(stream_.get_executor(), beast::bind_front_handler(&HttpSession<Stream>::do_read, shared_from_this()));
}

template <class Stream>
void HttpSession<Stream>::refuse() {
  refused_ = true;
  ++context_->refused_connections;
  net::dispatch(stream_.get_executor(), beast::bind_front_handler(&HttpSession<Stream>::do_read, shared_from_this()));
}

template <class Stream>
void HttpSession<Stream>::do_read() {
  const ServerPolicy policy = context_->policy();
  parser_.emplace();
  parser_->body_limit(policy.max_body_bytes);
  parser_->header_limit(static_cast<std::uint32_t>(policy.max_header_bytes));
  transport::expires_after(stream_, std::chrono::seconds(30));
  beast::http::async_read(stream_, buffer_, *parser_, beast::bind_front_handler(&HttpSession<Stream>::on_read, shared_from_this()));
}

template <class Stream>
void HttpSession<Stream>::on_read(beast::error_code ec, std::size_t) {
  started_ = std::chrono::steady_clock::now();
  if (ec == beast::http::error::end_of_stream || ec == net::error::eof || ec == beast::error::timeout ||
      ec == net::error::operation_aborted || ec == net::error::connection_reset) {
    transport::shutdown_send(stream_);
    return;
  }
  route_ = "other";
  path_.clear();
  caller_ = {};
  if (ec == beast::http::error::body_limit) {
    return send(Response::error(ApiError(beast::http::status::payload_too_large, "payload_too_large",
                                         "request body exceeds " + std::to_string(context_->policy().max_body_bytes) + " bytes")),
                false);
  }
  if (ec == beast::http::error::header_limit) {
    return send(Response::error(ApiError(beast::http::status::request_header_fields_too_large, "headers_too_large",
                                         "request headers are too large")),
                false);
  }
  if (ec) {
    return send(Response::error(ApiError(beast::http::status::bad_request, "bad_request",
                                         "malformed HTTP request: " + ec.message())),
                false);
  }
  handle(parser_->release());
}

template <class Stream>
void HttpSession<Stream>::handle(beast::http::request<beast::http::string_body>&& req) {
  method_ = req.method();
  origin_ = std::string(req[beast::http::field::origin]);
  const bool keep_alive = req.keep_alive() && !refused_;
  if (refused_) {
    return send(Response::error(ApiError(beast::http::status::service_unavailable, "too_many_connections",
                                         "the server is at its connection limit")),
                false);
  }
  const std::string client = ends_.client.to_string();
  auto request = to_request(req, client);
  if (!request) {
    return send(Response::error(ApiError(beast::http::status::bad_request, "bad_request", "malformed request target")),
                false);
  }
  route_ = context_->router->route_label(req.method(), request->path);
  path_ = request->path;
  const ServerPolicy policy = context_->policy();
  request->max_json_depth = policy.max_json_depth;
  // Counted per client address before any work, upgrades and static files included.
  if (const auto wait = context_->rate_limiter.admit(client, policy.rate_limit, std::chrono::steady_clock::now())) {
    ++context_->rate_limited;
    std::ostringstream why;
    why << "more than " << policy.rate_limit.per_s << " requests per second from this client (api.rate_limit_per_s)";
    Response r = Response::error(ApiError(beast::http::status::too_many_requests, "rate_limited", why.str()));
    r.headers.emplace_back("Retry-After", std::to_string(static_cast<long long>(std::ceil(*wait))));
    return send(std::move(r), keep_alive);
  }
  if (auto refused = misdirected(req, policy)) return send(std::move(*refused), false);
  // Browsers cannot set headers on a WebSocket: the token may come as ?access_token= there.
  if (!request->bearer && beast::websocket::is_upgrade(req) && request->query.count("access_token"))
    request->bearer = request->query["access_token"];
  caller_ = request->caller = context_->router->identify(request->bearer);

  if (beast::websocket::is_upgrade(req)) {
    if (request->path != "/api/v1/stream") {
      return send(Response::error(ApiError(beast::http::status::not_found, "not_found",
                                           "WebSocket upgrades are served at /api/v1/stream only")),
                  false);
    }
    route_ = request->path;  // not a Router route, but a route all the same (metrics labels)
    if (!context_->router->permits(Access::read, caller_.role)) {
      const bool sent = caller_.role != Role::none;
      return send(Response::error(ApiError(sent ? beast::http::status::forbidden : beast::http::status::unauthorized,
                                           sent ? "forbidden" : "unauthorized", "the stream needs a valid token")),
                  false);
    }
    if (context_->observers.request) context_->observers.request({method_, route_, path_, caller_, 101, 0.0});
    std::make_shared<WsSession<Stream>>(std::move(stream_), context_)->run(std::move(req));
    return;
  }

  if (req.method() == beast::http::verb::options && !origin_.empty()) {
    Response r;
    r.status = beast::http::status::no_content;
    r.content_type.clear();
    add_cors(r);
    return send(std::move(r), keep_alive);
  }

  // The reply may come from any thread; the write happens on this session's strand.
  auto self = shared_from_this();
  context_->router->dispatch(std::move(*request), [self, keep_alive](Response r) {
    net::post(self->stream_.get_executor(), [self, keep_alive, r = std::move(r)]() mutable {
      self->send(std::move(r), keep_alive);
    });
  });
}

template <class Stream>
std::optional<Response> HttpSession<Stream>::misdirected(const beast::http::request<beast::http::string_body>& req,
                                                const ServerPolicy& policy) const {
  const auto& local = ends_.local;
  const auto host = req[beast::http::field::host];
  if (!host_allowed(host, local, policy.allowed_hosts))
    return Response::error(ApiError(beast::http::status::misdirected_request, "misdirected_request",
                                    "Host '" + std::string(host.substr(0, 100)) + "' does not name this server (api.allowed_hosts)"));
  const auto origin = req.find(beast::http::field::origin);
  if (origin != req.end() && !origin_allowed(origin->value(), local, policy.allowed_hosts, policy.cors_origins))
    return Response::error(ApiError(beast::http::status::forbidden, "forbidden_origin",
                                    "requests from pages on " + std::string(origin->value()) +
                                        " are refused (api.cors_origins, api.allowed_hosts)"));
  return std::nullopt;
}

template <class Stream>
void HttpSession<Stream>::add_cors(Response& r) const {
  if (origin_.empty()) return;
  const auto origins = context_->policy().cors_origins;
  if (std::find(origins.begin(), origins.end(), origin_) == origins.end()) return;
  r.headers.emplace_back("Access-Control-Allow-Origin", origin_);
  r.headers.emplace_back("Vary", "Origin");
  r.headers.emplace_back("Access-Control-Allow-Methods", "GET, POST, PUT, PATCH, DELETE, OPTIONS");
  r.headers.emplace_back("Access-Control-Allow-Headers", "Authorization, Content-Type");
}

template <class Stream>
void HttpSession<Stream>::send(Response r, bool keep_alive) {
  add_cors(r);
  auto res = std::make_shared<beast::http::response<beast::http::string_body>>(r.status, 11);
  res->set(beast::http::field::server, "minderd");
  if (!r.content_type.empty()) res->set(beast::http::field::content_type, r.content_type);
  for (const auto& [k, v] : r.headers) res->set(k, v);
  if (method_ != beast::http::verb::head) res->body() = std::move(r.body);
  res->keep_alive(keep_alive);
  res->prepare_payload();
  if (method_ == beast::http::verb::head) res->content_length(r.body.size());
  response_ = res;
  if (context_->observers.request) {
    const std::chrono::duration<double, std::milli> took = std::chrono::steady_clock::now() - started_;
    context_->observers.request({method_, route_, path_, caller_, static_cast<unsigned>(r.status), took.count()});
  }
  transport::expires_after(stream_, std::chrono::seconds(30));
  beast::http::async_write(stream_, *res, beast::bind_front_handler(&HttpSession<Stream>::on_write, shared_from_this(), keep_alive));
}

template <class Stream>
void HttpSession<Stream>::on_write(bool keep_alive, beast::error_code ec, std::size_t) {
  response_.reset();
  if (ec) return;
  if (!keep_alive) {
    transport::shutdown_send(stream_);
    return;
  }
  do_read();
}

extern template class HttpSession<boost::beast::tcp_stream>;

}  // namespace minder::api
