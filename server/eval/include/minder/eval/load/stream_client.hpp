// A WebSocket client of /api/v1/stream for `minder-eval load`: subscribes to every topic with
// frames at `frame_fps` and reads until stopped, checking each message (JSON with seq, t and type;
// a `frame` header followed by its binary JPEG; no `error`). A slow reader waits `pause` after
// each message and has a small receive buffer, so the server's bounded queue for it overflows.
//
// Disconnects: the server may close a slow reader (its idle timeout: the reader is too slow to
// answer pings in time), which is the slow-reader policy and counted as such; any other lost
// connection is an error. Either way the client reconnects, so the load stays what was asked.
//
// Thread-safety: each client runs on its own strand of the given io_context; start() and stop()
// may be called from any thread; StreamTotals is atomics only.
#pragma once

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>

namespace minder::eval::load {

struct StreamTotals {
  std::atomic<std::uint64_t> messages{0};
  std::atomic<std::uint64_t> bytes{0};
  std::atomic<std::uint64_t> connect_failures{0};      // TCP connect or WebSocket handshake
  std::atomic<std::uint64_t> unexpected_disconnects{0};  // a reader that was not slow lost its connection
  std::atomic<std::uint64_t> slow_reader_closes{0};    // the server closed a slow reader
  std::atomic<std::uint64_t> bad_messages{0};          // not JSON, no seq/t/type, a frame header without its JPEG
  std::atomic<std::uint64_t> error_messages{0};        // {"type":"error"} from the server
  std::atomic<std::uint64_t> dropped_reported{0};      // the drops reported to the clients in `dropped` messages
  std::atomic<int> subscribed{0};                      // `subscribed` replies seen, reconnects included
};

class StreamClient {
 public:
  StreamClient(boost::asio::io_context& ioc, boost::asio::ip::tcp::endpoint ep, StreamTotals& totals,
               std::chrono::milliseconds pause, double frame_fps);
  ~StreamClient();
  void start();
  void stop();

 private:
  class Session;
  std::shared_ptr<Session> session_;
};

}  // namespace minder::eval::load
