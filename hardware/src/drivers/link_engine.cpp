#include "link_engine.hpp"

#include <algorithm>

#include <boost/asio/post.hpp>
#include <boost/asio/write.hpp>

namespace minder::hw::detail {

LinkEngine::LinkEngine(const net::any_io_executor& executor, PortOpener opener, LinkParams params,
                       LinkState identity)
    : strand_(net::make_strand(executor)),
      opener_(std::move(opener)),
      params_(params),
      backoff_timer_(strand_),
      deadline_timer_(strand_),
      tick_timer_(strand_),
      stop_timer_(strand_),
      write_timer_(strand_),
      state_(std::move(identity)) {
  state_.status = LinkStatus::disconnected;
}

void LinkEngine::start() {
  post([this] {
    if (started_ || stopping_) return;
    started_ = true;
    update([](LinkState& s) { s.status = LinkStatus::connecting; });
    do_open();
  });
}

std::future<void> LinkEngine::stop() {
  auto promise = std::make_shared<std::promise<void>>();
  auto future = promise->get_future();
  post([this, promise] {
    if (stop_promise_ || (stopping_ && !is_open())) {
      promise->set_value();
      return;
    }
    stopping_ = true;
    stop_promise_.emplace(std::move(*promise));
    backoff_timer_.cancel();
    if (!is_open()) {
      finish_stop();
      return;
    }
    on_stop();
    if (writes_.empty()) {
      finish_stop();
      return;
    }
    // The safe-state bytes get a bounded time to leave; a wedged port must not hang shutdown.
    stop_timer_.expires_after(params_.stop_flush_timeout);
    stop_timer_.async_wait([this, self = shared_from_this()](error_code ec) {
      if (!ec && stop_promise_) finish_stop();
    });
  });
  return future;
}

LinkState LinkEngine::link_state() const {
  std::lock_guard lock(mu_);
  return state_;
}

void LinkEngine::do_open() {
  if (stopping_) return;
  error_code ec;
  opening_ = opener_(strand_, ec);
  if (!opening_) {
    open_failed(ec);
    return;
  }
  opening_->async_wait_ready([this, self = shared_from_this(), attempt = ++open_attempt_](error_code ready_ec) {
    if (attempt != open_attempt_ || !opening_) return;  // stopped meanwhile
    if (ready_ec) {
      discard_opening();
      open_failed(ready_ec);
      return;
    }
    port_ = std::move(opening_);
    on_ready();
  });
}

void LinkEngine::open_failed(const error_code& ec) {
  const bool first = !ever_connected_ && attempts_ == 0;
  update([&](LinkState& s) {
    s.status = first ? LinkStatus::connecting : LinkStatus::reconnecting;
    s.reason = "open " + s.port + ": " + ec.message();
  });
  schedule_reconnect();
}

void LinkEngine::discard_opening() {
  ++open_attempt_;
  if (!opening_) return;
  opening_->close();
  net::post(strand_, [p = std::shared_ptr<BytePort>(std::move(opening_))] {});
}

void LinkEngine::on_ready() {
  ++generation_;
  attempts_ = 0;
  update([&](LinkState& s) {
    if (ever_connected_) ++s.counters.reconnects;
    s.status = LinkStatus::connecting;
    s.reason.clear();
  });
  ever_connected_ = true;
  do_read();
  on_open();
}

void LinkEngine::schedule_reconnect() {
  const auto shift = std::min(attempts_, 16U);
  const std::chrono::milliseconds grown = params_.backoff_initial * (1L << shift);
  const auto delay = std::min(grown, params_.backoff_max);
  ++attempts_;
  backoff_timer_.expires_after(delay);
  backoff_timer_.async_wait([this, self = shared_from_this()](error_code ec) {
    if (!ec) do_open();
  });
}

void LinkEngine::do_read() {
  port_->async_read_some(net::buffer(read_buffer_),
                         [this, self = shared_from_this(), gen = generation_](error_code ec, std::size_t n) {
                           if (gen != generation_) return;  // completion of a port already closed
                           if (ec) {
                             fail(LinkStatus::reconnecting, "read: " + ec.message());
                             return;
                           }
                           update([n](LinkState& s) { s.counters.bytes_in += n; });
                           // The buffer is reused by the next read, so it is consumed first.
                           on_bytes(ByteView(read_buffer_.data(), n));
                           if (gen == generation_) do_read();
                         });
}

void LinkEngine::send(Bytes bytes) {
  if (!is_open()) return;
  if (writes_.size() >= params_.max_queued_writes) {
    // Keep the one in flight (front); drop the oldest waiting message.
    writes_.erase(writes_.begin() + (write_in_flight_ ? 1 : 0));
    update([](LinkState& s) { ++s.counters.dropped_out; });
  }
  writes_.push_back(std::make_shared<const Bytes>(std::move(bytes)));
  if (!write_in_flight_) do_write();
}

void LinkEngine::do_write() {
  write_in_flight_ = true;
  const auto seq = ++write_seq_;
  // A port that stops draining (stalled adapter, nobody reading a pty) must not wedge the driver.
  write_timer_.expires_after(params_.write_timeout);
  write_timer_.async_wait([this, self = shared_from_this(), seq, gen = generation_](error_code ec) {
    if (ec || gen != generation_ || !write_in_flight_ || seq != write_seq_) return;
    note_timeout();
    fail(LinkStatus::reconnecting, "write timed out");
  });
  auto front = writes_.front();
  net::async_write(*port_, net::buffer(*front),
                   [this, self = shared_from_this(), front, gen = generation_](error_code ec, std::size_t n) {
                     if (gen != generation_) return;
                     write_in_flight_ = false;
                     write_timer_.cancel();
                     if (ec) {
                       fail(LinkStatus::reconnecting, "write: " + ec.message());
                       return;
                     }
                     update([n](LinkState& s) {
                       s.counters.bytes_out += n;
                       ++s.counters.messages_out;
                     });
                     writes_.pop_front();
                     if (!writes_.empty())
                       do_write();
                     else if (stopping_ && stop_promise_)
                       finish_stop();
                   });
}

void LinkEngine::mark_ready() {
  update([](LinkState& s) {
    s.status = LinkStatus::connected;
    s.reason.clear();
  });
}

void LinkEngine::close_port() {
  ++generation_;
  ++deadline_token_;
  deadline_timer_.cancel();
  tick_timer_.cancel();
  write_timer_.cancel();
  writes_.clear();
  write_in_flight_ = false;
  if (port_) {
    port_->close();
    // Destroyed after its aborted completions ran: they only compare the generation.
    net::post(strand_, [p = std::shared_ptr<BytePort>(std::move(port_))] {});
  }
}

void LinkEngine::fail(LinkStatus status, const std::string& reason) {
  if (!is_open()) return;
  if (stopping_) {
    finish_stop();
    return;
  }
  close_port();
  update([&](LinkState& s) {
    s.status = status;
    s.reason = reason;
    ++s.counters.errors;
  });
  on_down();
  raise_safety(state_.name + " link lost: " + reason);
  schedule_reconnect();
}

void LinkEngine::finish_stop() {
  stop_timer_.cancel();
  backoff_timer_.cancel();
  discard_opening();
  const bool was_open = is_open();
  close_port();
  update([](LinkState& s) {
    s.status = LinkStatus::disconnected;
    s.reason = "stopped";
  });
  if (was_open) on_down();
  if (stop_promise_) {
    stop_promise_->set_value();
    stop_promise_.reset();
  }
}

void LinkEngine::note_message() {
  update([](LinkState& s) {
    ++s.counters.messages_in;
    s.last_message = std::chrono::system_clock::now();
  });
}

void LinkEngine::note_discarded(std::uint64_t n) {
  if (n == 0) return;
  update([n](LinkState& s) { s.counters.discarded_bytes += n; });
}

void LinkEngine::note_device_error() {
  update([](LinkState& s) { ++s.counters.device_errors; });
}

void LinkEngine::note_timeout() {
  update([](LinkState& s) { ++s.counters.timeouts; });
}

void LinkEngine::expect_within(std::chrono::milliseconds d, std::function<void()> on_expiry) {
  const unsigned token = ++deadline_token_;
  deadline_timer_.expires_after(d);
  deadline_timer_.async_wait(
      [this, self = shared_from_this(), token, f = std::move(on_expiry)](error_code ec) {
        if (ec || token != deadline_token_ || !is_open()) return;
        note_timeout();
        f();
      });
}

void LinkEngine::met_deadline() {
  ++deadline_token_;
  deadline_timer_.cancel();
}

void LinkEngine::start_ticker(std::chrono::milliseconds period) {
  tick_period_ = period;
  if (!is_open()) return;
  tick_timer_.expires_after(period);
  tick_timer_.async_wait([this, self = shared_from_this(), gen = generation_](error_code ec) {
    if (ec || gen != generation_) return;
    on_tick();
    if (gen == generation_) start_ticker(tick_period_);
  });
}

void LinkEngine::raise_safety(const std::string& what) {
  if (safety_hook_) safety_hook_(what);
}

}  // namespace minder::hw::detail
