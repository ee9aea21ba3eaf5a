// RecordingBytePort — a BytePort decorator that passes every read and write through to the port
// it wraps and appends what actually crossed the link (the bytes a read returned, the bytes a write
// sent) to the link's LinkLogWriter, with the recording clock's time at completion.
//
// Thread-safety: as the wrapped port (one strand); the writer is shared and thread-safe.
#pragma once

#include <memory>

#include <minder/hardware/byte_port.hpp>
#include <minder/hardware/record/link_log.hpp>

namespace minder::hw {

class RecordingBytePort final : public BytePort {
 public:
  RecordingBytePort(std::unique_ptr<BytePort> inner, std::shared_ptr<LinkLogWriter> log);
  executor_type get_executor() override { return inner_->get_executor(); }
  void close() override { inner_->close(); }

 private:
  void do_wait_ready(ReadyHandler handler) override { inner_->async_wait_ready(std::move(handler)); }
  void do_read_some(net::mutable_buffer buffer, IoHandler handler) override;
  void do_write_some(net::const_buffer buffer, IoHandler handler) override;

  std::unique_ptr<BytePort> inner_;
  std::shared_ptr<LinkLogWriter> log_;
};

// Wraps every port `opener` makes in a RecordingBytePort writing to `log`.
[[nodiscard]] PortOpener recording_opener(PortOpener opener, std::shared_ptr<LinkLogWriter> log);

}  // namespace minder::hw
