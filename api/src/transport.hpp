// Internal: what the sessions need of their byte stream beyond an AsyncStream, chosen by what the
// stream has. beast::tcp_stream (the server's) has a socket and a timer: deadlines are set on it
// and a finished connection is half-closed, so the client reads the whole reply before EOF. A
// stream without them (Beast's test::stream, whose timing the test drives) has no deadline and
// is closed whole, which its peer also reads as EOF after the data.
#pragma once

#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core/error.hpp>

#include <chrono>
#include <cstddef>

namespace minder::api::transport {

template <class Stream>
void expires_after(Stream& s, std::chrono::steady_clock::duration d) {
  if constexpr (requires { s.expires_after(d); }) s.expires_after(d);
}

// The WebSocket layer keeps its own timeouts (websocket::stream_base::timeout).
template <class Stream>
void expires_never(Stream& s) {
  if constexpr (requires { s.expires_never(); }) s.expires_never();
}

template <class Stream>
void shutdown_send(Stream& s) {
  if constexpr (requires { s.socket(); }) {
    boost::beast::error_code ignored;
    s.socket().shutdown(boost::asio::ip::tcp::socket::shutdown_send, ignored);
  } else {
    s.close();
  }
}

// Bounds the kernel's send buffer (SO_SNDBUF; Linux doubles it for bookkeeping); a stream without
// a socket has none to bound.
template <class Stream>
void set_send_buffer(Stream& s, std::size_t bytes) {
  if constexpr (requires { s.socket(); }) {
    boost::beast::error_code ignored;
    s.socket().set_option(boost::asio::socket_base::send_buffer_size(static_cast<int>(bytes)), ignored);
  }
}

}  // namespace minder::api::transport
