#include <minder/hardware/record/recording_byte_port.hpp>

namespace minder::hw {

RecordingBytePort::RecordingBytePort(std::unique_ptr<BytePort> inner, std::shared_ptr<LinkLogWriter> log)
    : inner_(std::move(inner)), log_(std::move(log)) {}

void RecordingBytePort::do_read_some(net::mutable_buffer buffer, IoHandler handler) {
  inner_->async_read_some(buffer, [log = log_, buffer, h = std::move(handler)](error_code ec, std::size_t n) mutable {
    if (n > 0) log->append(Direction::from_device, buffer.data(), n);
    std::move(h)(ec, n);
  });
}

void RecordingBytePort::do_write_some(net::const_buffer buffer, IoHandler handler) {
  inner_->async_write_some(buffer, [log = log_, buffer, h = std::move(handler)](error_code ec, std::size_t n) mutable {
    if (n > 0) log->append(Direction::to_device, buffer.data(), n);
    std::move(h)(ec, n);
  });
}

PortOpener recording_opener(PortOpener opener, std::shared_ptr<LinkLogWriter> log) {
  return [opener = std::move(opener), log = std::move(log)](const net::any_io_executor& ex,
                                                            error_code& ec) -> std::unique_ptr<BytePort> {
    auto port = opener(ex, ec);
    if (!port) return nullptr;
    return std::make_unique<RecordingBytePort>(std::move(port), log);
  };
}

}  // namespace minder::hw
