// A BytePort over an implementation that stays alive until its own pending completions have
// run. The network ports start operations of their own (receives, retransmit and connect
// timers) whose handlers touch the port's state; those handlers capture a shared_ptr to the
// implementation, so destroying the BytePort right after close() — as LinkEngine does — leaves
// no completion pointing at freed memory. The implementation is released when the last of its
// aborted completions has run.
//
// Impl provides get_executor(), close() (idempotent), wait_ready(h), read_some(b, h) and
// write_some(b, h) with BytePort's contracts. Thread-safety: as Impl's (the strand it was opened on).
#pragma once

#include <memory>
#include <utility>

#include <minder/hardware/byte_port.hpp>

namespace minder::hw::detail {

template <class Impl>
class KeptAlivePort final : public BytePort {
 public:
  explicit KeptAlivePort(std::shared_ptr<Impl> impl) : impl_(std::move(impl)) {}
  ~KeptAlivePort() override { impl_->close(); }
  KeptAlivePort(const KeptAlivePort&) = delete;
  KeptAlivePort& operator=(const KeptAlivePort&) = delete;

  executor_type get_executor() override { return impl_->get_executor(); }
  void close() override { impl_->close(); }

 private:
  void do_wait_ready(ReadyHandler handler) override { impl_->wait_ready(std::move(handler)); }
  void do_read_some(net::mutable_buffer buffer, IoHandler handler) override {
    impl_->read_some(buffer, std::move(handler));
  }
  void do_write_some(net::const_buffer buffer, IoHandler handler) override {
    impl_->write_some(buffer, std::move(handler));
  }

  std::shared_ptr<Impl> impl_;
};

}  // namespace minder::hw::detail
