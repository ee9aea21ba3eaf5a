// Synchronous HTTP and WebSocket clients for tests against a real server on 127.0.0.1.
// Every read has a receive timeout (SO_RCVTIMEO), so a server that fails to answer fails the
// test instead of hanging it. Not thread-safe: one client per thread. Network errors throw
// boost::system::system_error. Compiled once into minder_test_http (http_client.cpp), so that a
// test does not instantiate Beast's client templates itself.
#pragma once

#include <boost/beast/http/verb.hpp>
#include <nlohmann/json.hpp>

#include <cstdint>
#include <map>
#include <memory>
#include <string>

namespace minder::test {

namespace http = boost::beast::http;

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

// One connection per request; the response body may be up to 64 MiB.
class HttpClient {
 public:
  explicit HttpClient(unsigned short port) : port_(port) {}

  HttpResult request(http::verb method, const std::string& target, const std::string& body = "",
                     const std::string& content_type = "application/json",
                     const std::map<std::string, std::string>& headers = {});

  HttpResult get(const std::string& target, const std::map<std::string, std::string>& headers = {}) {
    return request(http::verb::get, target, "", "", headers);
  }
  HttpResult patch_json(const std::string& target, const nlohmann::json& body,
                        const std::map<std::string, std::string>& headers = {}) {
    return request(http::verb::patch, target, body.dump(), "application/json", headers);
  }

 private:
  unsigned short port_;
};

// A WebSocket client of /api/v1/stream; the constructor completes the handshake.
class WsClient {
 public:
  WsClient(unsigned short port, const std::string& target = "/api/v1/stream",
           const std::map<std::string, std::string>& headers = {});
  ~WsClient();
  WsClient(const WsClient&) = delete;
  WsClient& operator=(const WsClient&) = delete;

  struct Message {
    bool binary = false;
    std::string data;
    [[nodiscard]] nlohmann::json json() const { return nlohmann::json::parse(data); }
  };

  Message read();
  // The next text message of the given type, skipping others (at most `limit` messages).
  nlohmann::json read_type(const std::string& type, int limit = 500);
  void send(const nlohmann::json& j) { send_text(j.dump()); }
  void send_text(const std::string& s);
  // The close code the server sent (a boost::beast::websocket::close_code), once a read failed
  // because the server closed the connection.
  [[nodiscard]] std::uint16_t close_code() const;
  // The socket's descriptor, for setting socket options.
  [[nodiscard]] int native_handle();

 private:
  struct Connection;
  std::unique_ptr<Connection> connection_;
};

}  // namespace minder::test
