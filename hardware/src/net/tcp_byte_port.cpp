// The raw-TCP BytePort: plain bytes on a TCP stream. The connect runs after open() against a
// deadline; reads and writes pass straight to the socket once it is ready.
#include <minder/hardware/visca_ip_port.hpp>

#include "kept_alive_port.hpp"

#include <memory>
#include <optional>

#include <boost/asio/connect.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/steady_timer.hpp>

namespace minder::hw {
namespace {

using tcp = net::ip::tcp;

// Its connect and deadline handlers hold it alive (detail::KeptAlivePort).
class TcpLink final : public std::enable_shared_from_this<TcpLink> {
 public:
  using executor_type = BytePort::executor_type;
  using IoHandler = BytePort::IoHandler;
  using ReadyHandler = BytePort::ReadyHandler;

  TcpLink(const net::any_io_executor& ex, std::chrono::milliseconds connect_timeout)
      : socket_(ex), timer_(ex), connect_timeout_(connect_timeout) {}

  void connect(const tcp::resolver::results_type& endpoints) {
    timer_.expires_after(connect_timeout_);
    timer_.async_wait([this, self = shared_from_this()](error_code ec) {
      if (ec || state_ != State::connecting) return;
      timed_out_ = true;
      error_code ignored;
      socket_.close(ignored);  // the connect completes with operation_aborted
    });
    net::async_connect(socket_, endpoints, [this, self = shared_from_this()](error_code ec, const tcp::endpoint&) {
      if (state_ == State::closed) return;
      timer_.cancel();
      if (timed_out_) ec = net::error::timed_out;
      if (!ec) {
        error_code ignored;
        socket_.set_option(tcp::no_delay(true), ignored);  // VISCA packets are tiny and latency-bound
      }
      state_ = ec ? State::failed : State::ready;
      error_ = ec;
      if (ready_handler_) {
        post(std::move(*ready_handler_), ec);
        ready_handler_.reset();
      }
    });
  }

  executor_type get_executor() { return socket_.get_executor(); }

  void close() {
    state_ = State::closed;
    timer_.cancel();
    error_code ignored;
    socket_.close(ignored);
    if (ready_handler_) {
      post(std::move(*ready_handler_), error_code(net::error::operation_aborted));
      ready_handler_.reset();
    }
  }

  void wait_ready(ReadyHandler handler) {
    if (state_ == State::connecting) {
      ready_handler_.emplace(std::move(handler));
      return;
    }
    post(std::move(handler), state_ == State::closed ? error_code(net::error::operation_aborted) : error_);
  }

  // The driver reads and writes only after the port is ready (LinkEngine waits for it).
  void read_some(net::mutable_buffer buffer, IoHandler handler) {
    socket_.async_read_some(buffer, std::move(handler));
  }
  void write_some(net::const_buffer buffer, IoHandler handler) {
    socket_.async_write_some(buffer, std::move(handler));
  }

 private:
  enum class State { connecting, ready, failed, closed };

  template <class Handler, class... Args>
  void post(Handler&& h, Args... args) {
    net::post(socket_.get_executor(), [h = std::forward<Handler>(h), args...]() mutable { std::move(h)(args...); });
  }

  tcp::socket socket_;
  net::steady_timer timer_;
  std::chrono::milliseconds connect_timeout_;
  State state_ = State::connecting;
  bool timed_out_ = false;
  error_code error_;
  std::optional<ReadyHandler> ready_handler_;
};

}  // namespace

PortOpener tcp_opener(std::string host, std::uint16_t port, std::chrono::milliseconds connect_timeout) {
  return [host = std::move(host), port, connect_timeout](const net::any_io_executor& ex,
                                                          error_code& ec) -> std::unique_ptr<BytePort> {
    tcp::resolver resolver(ex);
    const auto found = resolver.resolve(host, std::to_string(port), tcp::resolver::numeric_service, ec);
    if (ec) return nullptr;
    auto link = std::make_shared<TcpLink>(ex, connect_timeout);
    link->connect(found);
    return std::make_unique<detail::KeptAlivePort<TcpLink>>(std::move(link));
  };
}

}  // namespace minder::hw
