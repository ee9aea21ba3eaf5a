// The real serial port: boost::asio::serial_port at `baud`, 8N1, no flow control, configured through
// its termios options. A pty slave path works the same way (ptys accept and ignore the baud).
#pragma once

#include <memory>
#include <string>

#include <boost/asio/serial_port.hpp>

#include <minder/hardware/byte_port.hpp>

namespace minder::hw {

class SerialBytePort final : public BytePort {
 public:
  SerialBytePort(net::any_io_executor executor, unsigned baud);
  // Opens and configures `path`; on failure the port stays closed and the error is returned.
  [[nodiscard]] error_code open(const std::string& path);

  executor_type get_executor() override { return port_.get_executor(); }
  void close() override;

 private:
  void do_read_some(net::mutable_buffer buffer, IoHandler handler) override;
  void do_write_some(net::const_buffer buffer, IoHandler handler) override;

  net::serial_port port_;
  unsigned baud_;
};

// A PortOpener for `path` at `baud`.
[[nodiscard]] PortOpener serial_port_opener(std::string path, unsigned baud);

}  // namespace minder::hw
