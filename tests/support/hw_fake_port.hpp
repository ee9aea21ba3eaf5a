// A BytePort with no device behind it (Beast test::stream style): reads are served from a byte
// source (e.g. random noise), writes are recorded, and the N-th open can be made to fail.
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <optional>
#include <functional>
#include <memory>
#include <mutex>
#include <vector>

#include <boost/asio/post.hpp>

#include <minder/hardware/byte_port.hpp>

namespace minder::test {

// Shared between the test and every port the opener made.
struct FakeLine {
  // Next chunk to deliver to the driver; empty = nothing more (the read stays pending).
  std::function<std::vector<std::uint8_t>()> source;
  int failing_opens = 0;  // this many opens fail before one succeeds
  std::mutex mu;
  std::vector<std::uint8_t> written;
  std::uint64_t delivered = 0;
  int opens = 0;
};

class FakeBytePort final : public hw::BytePort {
 public:
  FakeBytePort(boost::asio::any_io_executor ex, std::shared_ptr<FakeLine> line)
      : ex_(std::move(ex)), line_(std::move(line)) {}
  executor_type get_executor() override { return ex_; }
  void close() override {
    closed_ = true;
    if (pending_) {
      auto h = std::move(*pending_);
      pending_.reset();
      boost::asio::post(ex_, [h = std::move(h)]() mutable {
        std::move(h)(boost::asio::error::operation_aborted, 0);
      });
    }
  }

 private:
  void do_read_some(boost::asio::mutable_buffer b, IoHandler h) override {
    std::vector<std::uint8_t> chunk;
    if (!closed_ && line_->source) chunk = line_->source();
    if (chunk.empty()) {
      pending_.emplace(std::move(h));  // nothing more: like a quiet line
      return;
    }
    const std::size_t n = std::min(chunk.size(), b.size());
    std::memcpy(b.data(), chunk.data(), n);
    {
      std::lock_guard lock(line_->mu);
      line_->delivered += n;
    }
    boost::asio::post(ex_, [h = std::move(h), n]() mutable { std::move(h)(boost::system::error_code{}, n); });
  }
  void do_write_some(boost::asio::const_buffer b, IoHandler h) override {
    {
      std::lock_guard lock(line_->mu);
      const auto* p = static_cast<const std::uint8_t*>(b.data());
      line_->written.insert(line_->written.end(), p, p + b.size());
    }
    boost::asio::post(ex_, [h = std::move(h), n = b.size()]() mutable { std::move(h)(boost::system::error_code{}, n); });
  }

  boost::asio::any_io_executor ex_;
  std::shared_ptr<FakeLine> line_;
  std::optional<IoHandler> pending_;
  bool closed_ = false;
};

inline hw::PortOpener fake_opener(std::shared_ptr<FakeLine> line) {
  return [line](const boost::asio::any_io_executor& ex, boost::system::error_code& ec) -> std::unique_ptr<hw::BytePort> {
    {
      std::lock_guard lock(line->mu);
      ++line->opens;
      if (line->failing_opens > 0) {
        --line->failing_opens;
        ec = boost::asio::error::no_such_device;
        return nullptr;
      }
    }
    return std::make_unique<FakeBytePort>(ex, line);
  };
}

}  // namespace minder::test
