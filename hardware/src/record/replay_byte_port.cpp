#include <minder/hardware/record/replay_byte_port.hpp>

#include <algorithm>
#include <cstring>
#include <optional>

#include <boost/asio/error.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/steady_timer.hpp>

namespace minder::hw {

ReplayLine::ReplayLine(LinkLog log, ReplayPacing pacing, std::chrono::steady_clock::time_point origin)
    : pacing_(pacing), origin_(origin) {
  for (const auto& c : log.chunks) {
    auto& stream = c.direction == Direction::from_device ? rx_ : tx_;
    stream.insert(stream.end(), c.bytes.begin(), c.bytes.end());
    if (c.direction == Direction::from_device) rx_chunks_.emplace_back(rx_.size(), c.t_ns);
  }
}

ReplayLine::Next ReplayLine::peek() {
  std::lock_guard lock(mu_);
  if (chunk_ >= rx_chunks_.size()) return {};
  const auto [end, t_ns] = rx_chunks_[chunk_];
  return {rx_.data() + rx_at_, end - rx_at_, origin_ + std::chrono::nanoseconds(t_ns)};
}

void ReplayLine::consume(std::size_t n) {
  std::lock_guard lock(mu_);
  rx_at_ += n;
  while (chunk_ < rx_chunks_.size() && rx_at_ >= rx_chunks_[chunk_].first) ++chunk_;
  delivered_ += n;
}

void ReplayLine::wrote(const std::uint8_t* data, std::size_t n) {
  std::lock_guard lock(mu_);
  std::uint64_t bad = 0;
  for (std::size_t i = 0; i < n; ++i, ++tx_at_)
    if (tx_at_ >= tx_.size() || tx_[tx_at_] != data[i]) ++bad;
  written_ += n;
  mismatches_ += bad;
}

namespace {

class ReplayBytePort final : public BytePort {
 public:
  ReplayBytePort(net::any_io_executor ex, std::shared_ptr<ReplayLine> line)
      : ex_(std::move(ex)), timer_(ex_), line_(std::move(line)) {}
  ~ReplayBytePort() override { close(); }

  executor_type get_executor() override { return ex_; }
  void close() override {
    *closed_ = true;
    timer_.cancel();
    if (quiet_) {
      auto h = std::move(*quiet_);
      quiet_.reset();
      net::post(ex_, [h = std::move(h)]() mutable { std::move(h)(net::error::operation_aborted, 0); });
    }
  }

 private:
  void do_read_some(net::mutable_buffer buffer, IoHandler handler) override {
    if (*closed_) return net::post(ex_, [h = std::move(handler)]() mutable { std::move(h)(net::error::bad_descriptor, 0); });
    const auto next = line_->peek();
    if (next.size == 0) {
      // A device with nothing more to say. The read counts as no work: a driver always has its
      // timers, and a test runs the context again after close().
      quiet_ = std::move(handler);
      return;
    }
    if (line_->pacing() == ReplayPacing::recorded && next.due > std::chrono::steady_clock::now()) {
      timer_.expires_at(next.due);
      timer_.async_wait([line = line_, closed = closed_, buffer, h = std::move(handler)](error_code ec) mutable {
        if (ec || *closed) return std::move(h)(net::error::operation_aborted, 0);
        deliver(*line, buffer, std::move(h));
      });
      return;
    }
    // Posted, never inline: a completion must not run inside the initiating call. The lambda owns
    // what it touches, so it is safe even if the driver drops the port first.
    net::post(ex_, [line = line_, closed = closed_, buffer, h = std::move(handler)]() mutable {
      if (*closed) return std::move(h)(net::error::operation_aborted, 0);
      deliver(*line, buffer, std::move(h));
    });
  }

  static void deliver(ReplayLine& line, net::mutable_buffer buffer, IoHandler handler) {
    const auto next = line.peek();
    const std::size_t n = std::min(next.size, buffer.size());
    if (n > 0) std::memcpy(buffer.data(), next.data, n);
    line.consume(n);
    std::move(handler)(error_code{}, n);
  }

  void do_write_some(net::const_buffer buffer, IoHandler handler) override {
    if (*closed_) return net::post(ex_, [h = std::move(handler)]() mutable { std::move(h)(net::error::bad_descriptor, 0); });
    line_->wrote(static_cast<const std::uint8_t*>(buffer.data()), buffer.size());
    net::post(ex_, [n = buffer.size(), h = std::move(handler)]() mutable { std::move(h)(error_code{}, n); });
  }

  net::any_io_executor ex_;
  net::steady_timer timer_;
  std::shared_ptr<ReplayLine> line_;
  std::optional<IoHandler> quiet_;
  std::shared_ptr<bool> closed_ = std::make_shared<bool>(false);  // shared with queued completions
};

}  // namespace

PortOpener replay_opener(std::shared_ptr<ReplayLine> line) {
  return [line = std::move(line)](const net::any_io_executor& ex, error_code&) -> std::unique_ptr<BytePort> {
    return std::make_unique<ReplayBytePort>(ex, line);
  };
}

}  // namespace minder::hw
