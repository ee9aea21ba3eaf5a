#include <minder/api/http_server.hpp>

#include "http_session.hpp"

#include <boost/asio/strand.hpp>

#include <charconv>

namespace minder::api {

namespace net = boost::asio;
namespace beast = boost::beast;
using tcp = net::ip::tcp;

class HttpServer::Listener : public std::enable_shared_from_this<Listener> {
 public:
  Listener(net::io_context& ioc, const tcp::endpoint& ep, std::shared_ptr<ServerContext> context)
      : ioc_(ioc), acceptor_(net::make_strand(ioc)), context_(std::move(context)) {
    acceptor_.open(ep.protocol());
    acceptor_.set_option(net::socket_base::reuse_address(true));
    acceptor_.bind(ep);
    acceptor_.listen(net::socket_base::max_listen_connections);
  }

  void start() { do_accept(); }
  void stop() {
    net::post(acceptor_.get_executor(), [self = shared_from_this()] {
      beast::error_code ignored;
      self->acceptor_.close(ignored);
    });
  }
  tcp::endpoint local_endpoint() const { return acceptor_.local_endpoint(); }

 private:
  void do_accept() {
    acceptor_.async_accept(net::make_strand(ioc_), beast::bind_front_handler(&Listener::on_accept, shared_from_this()));
  }

  void on_accept(beast::error_code ec, tcp::socket socket) {
    if (ec == net::error::operation_aborted || !acceptor_.is_open()) return;
    if (!ec) {
      beast::error_code ignored;
      ConnectionEnds ends{socket.remote_endpoint(ignored).address(), socket.local_endpoint(ignored).address()};
      auto session = std::make_shared<HttpSession<beast::tcp_stream>>(beast::tcp_stream(std::move(socket)),
                                                                       std::move(ends), context_);
      if (context_->connections.load() >= context_->policy().max_connections) session->refuse();
      else session->run();
    }
    // A failed accept (e.g. out of descriptors) must not end the loop.
    do_accept();
  }

  net::io_context& ioc_;
  tcp::acceptor acceptor_;
  std::shared_ptr<ServerContext> context_;
};

HttpServer::HttpServer(net::io_context& ioc, const tcp::endpoint& endpoint, std::shared_ptr<const Router> router,
                       std::shared_ptr<Broadcaster> broadcaster, ServerPolicy policy,
                       std::function<std::string()> hello, ServerObservers observers)
    : context_(std::make_shared<ServerContext>()) {
  context_->router = std::move(router);
  context_->broadcaster = std::move(broadcaster);
  context_->hello = std::move(hello);
  context_->observers = std::move(observers);
  context_->set_policy(std::move(policy));
  listener_ = std::make_shared<Listener>(ioc, endpoint, context_);
}

HttpServer::~HttpServer() = default;

void HttpServer::start() { listener_->start(); }

void HttpServer::stop() {
  listener_->stop();
  context_->broadcaster->close_all();
}

tcp::endpoint HttpServer::local_endpoint() const { return listener_->local_endpoint(); }

tcp::endpoint parse_endpoint(const std::string& host_port) {
  const auto colon = host_port.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == host_port.size())
    throw std::invalid_argument("expected HOST:PORT, got '" + host_port + "'");
  std::string host = host_port.substr(0, colon);
  if (host.size() > 2 && host.front() == '[' && host.back() == ']') host = host.substr(1, host.size() - 2);
  const std::string port_text = host_port.substr(colon + 1);
  unsigned port = 0;
  auto [end, ec] = std::from_chars(port_text.data(), port_text.data() + port_text.size(), port);
  if (ec != std::errc() || end != port_text.data() + port_text.size() || port > 65535)
    throw std::invalid_argument("bad port '" + port_text + "'");
  if (host == "localhost") host = "127.0.0.1";
  beast::error_code aec;
  const auto address = net::ip::make_address(host, aec);
  if (aec) throw std::invalid_argument("'" + host + "' is not an IP address (use 127.0.0.1, 0.0.0.0 or ::)");
  return {address, static_cast<unsigned short>(port)};
}

bool is_loopback(const net::ip::address& a) { return a.is_loopback(); }

}  // namespace minder::api
