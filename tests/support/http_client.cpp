#include "support/http_client.hpp"

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>

#include <sys/socket.h>

#include <chrono>
#include <stdexcept>

namespace minder::test {

namespace net = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using tcp = net::ip::tcp;

namespace {

void set_receive_timeout(tcp::socket& s, std::chrono::milliseconds t) {
  timeval tv{static_cast<time_t>(t.count() / 1000), static_cast<suseconds_t>((t.count() % 1000) * 1000)};
  ::setsockopt(s.native_handle(), SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
}

}  // namespace

HttpResult HttpClient::request(http::verb method, const std::string& target, const std::string& body,
                               const std::string& content_type, const std::map<std::string, std::string>& headers) {
  net::io_context ioc;
  tcp::socket socket(ioc);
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

struct WsClient::Connection {
  net::io_context ioc;
  websocket::stream<tcp::socket> ws{ioc};
};

WsClient::WsClient(unsigned short port, const std::string& target, const std::map<std::string, std::string>& headers)
    : connection_(std::make_unique<Connection>()) {
  auto& ws = connection_->ws;
  ws.next_layer().connect({net::ip::make_address("127.0.0.1"), port});
  set_receive_timeout(ws.next_layer(), std::chrono::seconds(10));
  ws.set_option(websocket::stream_base::decorator([headers](websocket::request_type& req) {
    for (const auto& [k, v] : headers) req.set(k, v);
  }));
  ws.handshake("127.0.0.1", target);
}

WsClient::~WsClient() = default;

WsClient::Message WsClient::read() {
  beast::flat_buffer buffer;
  connection_->ws.read(buffer);
  return {connection_->ws.got_binary(), beast::buffers_to_string(buffer.data())};
}

nlohmann::json WsClient::read_type(const std::string& type, int limit) {
  for (int i = 0; i < limit; ++i) {
    const Message m = read();
    if (m.binary) continue;
    auto j = m.json();
    if (j.value("type", "") == type) return j;
  }
  throw std::runtime_error("no message of type " + type);
}

void WsClient::send_text(const std::string& s) {
  connection_->ws.text(true);
  connection_->ws.write(net::buffer(s));
}

std::uint16_t WsClient::close_code() const { return connection_->ws.reason().code; }

int WsClient::native_handle() { return connection_->ws.next_layer().native_handle(); }

}  // namespace minder::test
