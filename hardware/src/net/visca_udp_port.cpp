// The VISCA-over-IP BytePort: a connected UDP socket, the controller session, and one retransmit
// timer. Replies the session delivers are queued as bytes for the driver's reads.
#include <minder/hardware/visca_ip_port.hpp>

#include "kept_alive_port.hpp"

#include <algorithm>
#include <array>
#include <memory>
#include <optional>

#include <boost/asio/ip/udp.hpp>
#include <boost/asio/steady_timer.hpp>

#include <minder/hardware/codec/visca.hpp>
#include <minder/hardware/net/visca_ip_session.hpp>

namespace minder::hw {
namespace {

using udp = net::ip::udp;

// Its receive, send and timer handlers hold it alive (detail::KeptAlivePort).
class ViscaUdpLink final : public std::enable_shared_from_this<ViscaUdpLink> {
 public:
  using executor_type = BytePort::executor_type;
  using IoHandler = BytePort::IoHandler;
  using ReadyHandler = BytePort::ReadyHandler;

  ViscaUdpLink(const net::any_io_executor& ex, const ViscaIpParams& p)
      : socket_(ex), timer_(ex), params_(p), session_(visca_ip::SessionParams{p.max_retransmits}) {}

  error_code open(const udp::endpoint& camera) {
    error_code ec;
    socket_.open(camera.protocol(), ec);
    if (!ec) socket_.connect(camera, ec);
    if (ec) {
      error_code ignored;
      socket_.close(ignored);
      return ec;
    }
    do_receive();
    transmit(session_.start());
    return {};
  }

  executor_type get_executor() { return socket_.get_executor(); }

  void close() {
    if (closed_) return;
    closed_ = true;
    timer_.cancel();
    error_code ignored;
    socket_.close(ignored);
    finish(net::error::operation_aborted);
  }

  void wait_ready(ReadyHandler handler) {
    if (session_.ready() || error_) return post(std::move(handler), error_);
    ready_handler_.emplace(std::move(handler));
  }

  void read_some(net::mutable_buffer buffer, IoHandler handler) {
    read_.emplace(PendingRead{buffer, std::move(handler)});
    serve_read();
  }

  void write_some(net::const_buffer buffer, IoHandler handler) {
    if (error_) return post(std::move(handler), error_, std::size_t{0});
    const ByteView bytes(static_cast<const std::uint8_t*>(buffer.data()), buffer.size());
    for (auto& packet : framer_.feed(bytes))
      if (auto datagram = session_.submit(std::move(packet))) transmit(std::move(*datagram));
    write_.emplace(PendingWrite{buffer.size(), std::move(handler)});
    serve_write();
  }

 private:
  struct PendingRead {
    net::mutable_buffer buffer;
    IoHandler handler;
  };
  struct PendingWrite {
    std::size_t size;
    IoHandler handler;
  };

  template <class Handler, class... Args>
  void post(Handler&& h, Args... args) {
    net::post(socket_.get_executor(), [h = std::forward<Handler>(h), args...]() mutable { std::move(h)(args...); });
  }

  void transmit(Bytes datagram) {
    auto d = std::make_shared<const Bytes>(std::move(datagram));
    socket_.async_send(net::buffer(*d), [this, self = shared_from_this(), d](error_code ec, std::size_t) {
      if (!closed_ && ec) fail(ec);
    });
    arm_timer();
  }

  // Each transmission restarts the retransmit timer; it runs while a message is in flight.
  void arm_timer() {
    const auto token = ++timer_token_;
    timer_.expires_after(params_.retransmit_timeout);
    timer_.async_wait([this, self = shared_from_this(), token](error_code ec) {
      if (ec || closed_ || token != timer_token_ || !session_.in_flight()) return;
      if (auto again = session_.on_timeout())
        transmit(std::move(*again));
      else
        fail(net::error::timed_out);
    });
  }

  void do_receive() {
    socket_.async_receive(net::buffer(rx_), [this, self = shared_from_this()](error_code ec, std::size_t n) {
      if (closed_) return;
      if (ec) return fail(ec);
      auto step = session_.receive(ByteView(rx_.data(), n));
      for (const auto& reply : step.deliver) inbound_.insert(inbound_.end(), reply.begin(), reply.end());
      if (step.send) transmit(std::move(*step.send));
      if (!session_.in_flight()) {
        ++timer_token_;
        timer_.cancel();
      }
      if (ready_handler_ && session_.ready()) {
        post(std::move(*ready_handler_), error_code{});
        ready_handler_.reset();
      }
      serve_read();
      serve_write();
      do_receive();
    });
  }

  void serve_read() {
    if (!read_ || (inbound_.empty() && !error_)) return;
    if (inbound_.empty()) return finish_read(error_);
    const auto n = std::min(read_->buffer.size(), inbound_.size());
    std::copy_n(inbound_.begin(), n, static_cast<std::uint8_t*>(read_->buffer.data()));
    inbound_.erase(inbound_.begin(), inbound_.begin() + static_cast<std::ptrdiff_t>(n));
    auto h = std::move(read_->handler);
    read_.reset();
    post(std::move(h), error_code{}, n);
  }

  // A write is done once none of its packets waits behind the message in flight.
  void serve_write() {
    if (!write_ || session_.queued() > 0) return;
    auto w = std::move(*write_);
    write_.reset();
    post(std::move(w.handler), error_code{}, w.size);
  }

  void finish_read(const error_code& ec) {
    auto h = std::move(read_->handler);
    read_.reset();
    post(std::move(h), ec, std::size_t{0});
  }

  void fail(const error_code& ec) {
    if (error_) return;
    error_ = ec;
    timer_.cancel();
    finish(ec);
  }

  void finish(const error_code& ec) {
    if (ready_handler_) {
      post(std::move(*ready_handler_), ec);
      ready_handler_.reset();
    }
    if (read_) finish_read(ec);
    if (write_) {
      auto h = std::move(write_->handler);
      write_.reset();
      post(std::move(h), ec, std::size_t{0});
    }
  }

  udp::socket socket_;
  net::steady_timer timer_;
  ViscaIpParams params_;
  visca_ip::ControllerSession session_;
  visca::Framer framer_;
  std::array<std::uint8_t, 2048> rx_{};
  Bytes inbound_;
  std::optional<PendingRead> read_;
  std::optional<PendingWrite> write_;
  std::optional<ReadyHandler> ready_handler_;
  error_code error_;
  unsigned timer_token_ = 0;
  bool closed_ = false;
};

}  // namespace

PortOpener visca_udp_opener(std::string host, std::uint16_t port, ViscaIpParams params) {
  return [host = std::move(host), port, params](const net::any_io_executor& ex,
                                                 error_code& ec) -> std::unique_ptr<BytePort> {
    udp::resolver resolver(ex);
    const auto found = resolver.resolve(host, std::to_string(port), udp::resolver::numeric_service, ec);
    if (ec) return nullptr;
    if (found.empty()) {
      ec = net::error::host_not_found;
      return nullptr;
    }
    auto link = std::make_shared<ViscaUdpLink>(ex, params);
    ec = link->open(found.begin()->endpoint());
    if (ec) return nullptr;
    return std::make_unique<detail::KeptAlivePort<ViscaUdpLink>>(std::move(link));
  };
}

}  // namespace minder::hw
