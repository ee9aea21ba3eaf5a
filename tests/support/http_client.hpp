// Synchronous HTTP and WebSocket clients for tests against a real server on 127.0.0.1.
// Every read has a receive timeout (SO_RCVTIMEO), so a server that fails to answer fails the
// test instead of hanging it. Not thread-safe: one client per thread.
#pragma once

#include <boost/asio/connect.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <nlohmann/json.hpp>

#include <sys/socket.h>

#include <chrono>
#include <map>
#include <optional>
#include <string>

namespace minder::test {

namespace net = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using tcp = net::ip::tcp;

inline void set_receive_timeout(tcp::socket& s, std::chrono::milliseconds t) {
  timeval tv{static_cast<time_t>(t.count() / 1000), static_cast<suseconds_t>((t.count() % 1000) * 1000)};
  ::setsockopt(s.native_handle(), SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
}

struct HttpResult {
  unsigned status = 0;
  std::string body;
  std::map<std::string, std::string> headers;
  [[nodiscard]] nlohmann::json json() const { return nlohmann::json::parse(body); }
};

// The headers of a WebSocket upgrade, for sending one with HttpClient and reading its status.
inline const std::map<std::string, std::string> kUpgradeHeaders = {{"Connection", "Upgrade"},
                                                                   {"Upgrade", "websocket"},
                                                                   {"Sec-WebSocket-Version", "13"},
                                                                   {"Sec-WebSocket-Key", "dGhlIHNhbXBsZSBub25jZQ=="}};

class HttpClient {
 public:
  explicit HttpClient(unsigned short port) : port_(port) {}

  HttpResult request(http::verb method, const std::string& target, const std::string& body = "",
                     const std::string& content_type = "application/json",
                     const std::map<std::string, std::string>& headers = {}) {
    tcp::socket socket(ioc_);
    socket.connect({net::ip::make_address("127.0.0.1"), port_});
    set_receive_timeout(socket, std::chrono::seconds(10));
    http::request<http::string_body> req{method, target, 11};
    req.set(http::field::host, "127.0.0.1");
    if (!body.empty() || method == http::verb::post || method == http::verb::patch || method == http::verb::put) {
      req.set(http::field::content_type, content_type);
      req.body() = body;
    }
    for (const auto& [k, v] : headers) req.set(k, v);
    req.prepare_payload();
    http::write(socket, req);
    beast::flat_buffer buffer;
    http::response_parser<http::string_body> parser;
    parser.body_limit(64 * 1024 * 1024);
    http::read(socket, buffer, parser);
    const auto& res = parser.get();
    HttpResult out;
    out.status = res.result_int();
    out.body = res.body();
    for (const auto& f : res) out.headers[std::string(f.name_string())] = std::string(f.value());
    return out;
  }

  HttpResult get(const std::string& target, const std::map<std::string, std::string>& headers = {}) {
    return request(http::verb::get, target, "", "", headers);
  }
  HttpResult patch_json(const std::string& target, const nlohmann::json& body,
                        const std::map<std::string, std::string>& headers = {}) {
    return request(http::verb::patch, target, body.dump(), "application/json", headers);
  }

 private:
  net::io_context ioc_;
  unsigned short port_;
};

// A WebSocket client of /api/v1/stream.
class WsClient {
 public:
  WsClient(unsigned short port, const std::string& target = "/api/v1/stream",
           const std::map<std::string, std::string>& headers = {})
      : ws_(ioc_) {
    ws_.next_layer().connect({net::ip::make_address("127.0.0.1"), port});
    set_receive_timeout(ws_.next_layer(), std::chrono::seconds(10));
    ws_.set_option(websocket::stream_base::decorator([headers](websocket::request_type& req) {
      for (const auto& [k, v] : headers) req.set(k, v);
    }));
    ws_.handshake("127.0.0.1", target);
  }

  struct Message {
    bool binary = false;
    std::string data;
    [[nodiscard]] nlohmann::json json() const { return nlohmann::json::parse(data); }
  };

  Message read() {
    beast::flat_buffer buffer;
    ws_.read(buffer);
    return {ws_.got_binary(), beast::buffers_to_string(buffer.data())};
  }
  // The next text message of the given type, skipping others (at most `limit` messages).
  nlohmann::json read_type(const std::string& type, int limit = 500) {
    for (int i = 0; i < limit; ++i) {
      const Message m = read();
      if (m.binary) continue;
      auto j = m.json();
      if (j.value("type", "") == type) return j;
    }
    throw std::runtime_error("no message of type " + type);
  }
  void send(const nlohmann::json& j) {
    ws_.text(true);
    ws_.write(net::buffer(j.dump()));
  }
  void send_text(const std::string& s) {
    ws_.text(true);
    ws_.write(net::buffer(s));
  }
  websocket::stream<tcp::socket>& stream() { return ws_; }

 private:
  net::io_context ioc_;
  websocket::stream<tcp::socket> ws_;
};

}  // namespace minder::test
