// hw::BytePort — the seam every driver talks through: a type-erased AsyncStream (so
// net::async_read / net::async_write work on it) over a serial port, a pty, a network link to a
// camera (visca_ip_port.hpp), or a test fake.
// Not thread-safe: use it from the executor it was created on (the driver's strand).
#pragma once

#include <cstddef>

#include <boost/asio/any_completion_handler.hpp>
#include <boost/asio/any_io_executor.hpp>
#include <boost/asio/async_result.hpp>
#include <boost/asio/buffer.hpp>
#include <boost/asio/post.hpp>
#include <boost/system/error_code.hpp>

#include <minder/hardware/port_opener.hpp>

namespace minder::hw {

namespace net = boost::asio;
using boost::system::error_code;

class BytePort {
 public:
  using IoHandler = net::any_completion_handler<void(error_code, std::size_t)>;
  using ReadyHandler = net::any_completion_handler<void(error_code)>;
  using executor_type = net::any_io_executor;

  virtual ~BytePort() = default;
  virtual executor_type get_executor() = 0;
  // Cancels pending operations (they complete with operation_aborted) and releases the device.
  virtual void close() = 0;

  // Completes once the port can carry bytes: at once for a serial line or a pty; after the connect
  // or the protocol's session setup for a network port, which bounds that wait itself. An error
  // means the port never became usable, which the driver treats like a failed open.
  template <class Token>
  auto async_wait_ready(Token&& token) {
    return net::async_initiate<Token, void(error_code)>([this](auto handler) { do_wait_ready(std::move(handler)); },
                                                        token);
  }

  template <class MutableBuffers, class Token>
  auto async_read_some(const MutableBuffers& buffers, Token&& token) {
    return net::async_initiate<Token, void(error_code, std::size_t)>(
        [this](auto handler, net::mutable_buffer b) { do_read_some(b, std::move(handler)); }, token,
        net::mutable_buffer(*net::buffer_sequence_begin(buffers)));
  }
  template <class ConstBuffers, class Token>
  auto async_write_some(const ConstBuffers& buffers, Token&& token) {
    return net::async_initiate<Token, void(error_code, std::size_t)>(
        [this](auto handler, net::const_buffer b) { do_write_some(b, std::move(handler)); }, token,
        net::const_buffer(*net::buffer_sequence_begin(buffers)));
  }

 private:
  virtual void do_wait_ready(ReadyHandler handler) {
    net::post(get_executor(), [h = std::move(handler)]() mutable { std::move(h)(error_code{}); });
  }
  virtual void do_read_some(net::mutable_buffer buffer, IoHandler handler) = 0;
  virtual void do_write_some(net::const_buffer buffer, IoHandler handler) = 0;
};

}  // namespace minder::hw
