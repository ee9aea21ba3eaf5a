#include <minder/hardware/serial_byte_port.hpp>

namespace minder::hw {

SerialBytePort::SerialBytePort(net::any_io_executor executor, unsigned baud)
    : port_(std::move(executor)), baud_(baud) {}

error_code SerialBytePort::open(const std::string& path) {
  error_code ec;
  port_.open(path, ec);
  if (ec) return ec;
  // Asio's open already puts the line in raw mode; these set the frame the devices expect.
  using sp = net::serial_port_base;
  port_.set_option(sp::baud_rate(baud_), ec);
  if (!ec) port_.set_option(sp::character_size(8), ec);
  if (!ec) port_.set_option(sp::parity(sp::parity::none), ec);
  if (!ec) port_.set_option(sp::stop_bits(sp::stop_bits::one), ec);
  if (!ec) port_.set_option(sp::flow_control(sp::flow_control::none), ec);
  if (ec) {
    error_code ignored;
    port_.close(ignored);
  }
  return ec;
}

void SerialBytePort::close() {
  error_code ignored;
  port_.close(ignored);
}

void SerialBytePort::do_read_some(net::mutable_buffer buffer, IoHandler handler) {
  port_.async_read_some(buffer, std::move(handler));
}

void SerialBytePort::do_write_some(net::const_buffer buffer, IoHandler handler) {
  port_.async_write_some(buffer, std::move(handler));
}

PortOpener serial_port_opener(std::string path, unsigned baud) {
  return [path = std::move(path), baud](const net::any_io_executor& ex, error_code& ec) -> std::unique_ptr<BytePort> {
    auto port = std::make_unique<SerialBytePort>(ex, baud);
    ec = port->open(path);
    if (ec) return nullptr;
    return port;
  };
}

}  // namespace minder::hw
