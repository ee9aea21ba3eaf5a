// The machinery every serial driver shares, on one strand: open through a PortOpener (a port that
// is open but not yet ready — a TCP connect, a VISCA-over-IP RESET — counts as opening, and its
// failure as a failed open: no safety stop, retried with backoff), a read loop
// feeding on_bytes(), a bounded write queue with one write in flight, a request deadline, a ticker,
// failure → close → reconnect with exponential backoff, and the published LinkState.
// Everything except the Driver entry points runs on the strand.
#pragma once

#include <array>
#include <chrono>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include <boost/asio/steady_timer.hpp>
#include <boost/asio/strand.hpp>

#include <minder/hardware/byte_port.hpp>
#include <minder/hardware/codec/bytes.hpp>
#include <minder/hardware/driver.hpp>

namespace minder::hw::detail {

inline LinkState link_identity(std::string name, std::string driver, std::string port) {
  LinkState s;
  s.name = std::move(name);
  s.driver = std::move(driver);
  s.port = std::move(port);
  return s;
}

class LinkEngine : public virtual Driver, public std::enable_shared_from_this<LinkEngine> {
 public:
  void set_safety_hook(SafetyHook hook) override { safety_hook_ = std::move(hook); }
  void start() override;
  std::future<void> stop() override;
  [[nodiscard]] LinkState link_state() const override;

 protected:
  using Strand = net::strand<net::any_io_executor>;
  using Clock = std::chrono::steady_clock;

  LinkEngine(const net::any_io_executor& executor, PortOpener opener, LinkParams params, LinkState identity);

  // Runs `f` on the strand, keeping this driver alive until it ran. Any thread.
  template <class F>
  void post(F&& f) {
    net::post(strand_, [self = shared_from_this(), f = std::forward<F>(f)]() mutable { f(); });
  }

  // --- strand only ---
  [[nodiscard]] bool is_open() const { return port_ != nullptr; }
  [[nodiscard]] bool stopping() const { return stopping_; }
  void send(Bytes bytes);
  // The handshake succeeded: status becomes connected.
  void mark_ready();
  // Drops the port; `status` is reconnecting (I/O trouble) or error (device misbehaving).
  void fail(LinkStatus status, const std::string& reason);
  void note_message();
  void note_discarded(std::uint64_t n);
  void note_device_error();
  void note_timeout();
  // One deadline at a time: `on_expiry` runs if met_deadline() is not called within `d`.
  void expect_within(std::chrono::milliseconds d, std::function<void()> on_expiry);
  void met_deadline();
  // on_tick() every `period` while the port is open (restarted on each open).
  void start_ticker(std::chrono::milliseconds period);
  void raise_safety(const std::string& what);

  virtual void on_open() = 0;                 // port open: start the handshake
  virtual void on_bytes(ByteView bytes) = 0;  // input, as it arrives
  virtual void on_down() = 0;                 // port gone (failure or stop): reset protocol state
  virtual void on_stop() {}                   // about to close for good: send() the safe state
  virtual void on_tick() {}

  Strand strand_;

 private:
  void do_open();
  void on_ready();
  void open_failed(const error_code& ec);
  void discard_opening();
  void schedule_reconnect();
  void do_read();
  void do_write();
  void close_port();
  void finish_stop();
  template <class F>
  void update(F&& f) {
    std::lock_guard lock(mu_);
    f(state_);
  }

  PortOpener opener_;
  LinkParams params_;
  SafetyHook safety_hook_;
  std::unique_ptr<BytePort> port_;
  std::unique_ptr<BytePort> opening_;  // opened, waiting for async_wait_ready
  unsigned open_attempt_ = 0;          // identifies the wait of opening_
  net::steady_timer backoff_timer_;
  net::steady_timer deadline_timer_;
  net::steady_timer tick_timer_;
  net::steady_timer stop_timer_;
  net::steady_timer write_timer_;
  std::chrono::milliseconds tick_period_{0};
  std::array<std::uint8_t, 1024> read_buffer_{};
  std::deque<std::shared_ptr<const Bytes>> writes_;
  bool write_in_flight_ = false;
  unsigned generation_ = 0;  // bumps on every open/close; stale completions compare and return
  unsigned deadline_token_ = 0;
  std::uint64_t write_seq_ = 0;  // identifies the write in flight for its deadline
  unsigned attempts_ = 0;
  bool ever_connected_ = false;
  bool started_ = false;
  bool stopping_ = false;
  std::optional<std::promise<void>> stop_promise_;

  mutable std::mutex mu_;
  LinkState state_;
};

}  // namespace minder::hw::detail
