// The health of one device link, as every driver reports it. A plain value: drivers keep one behind
// a mutex and hand out copies (snapshots) to any thread that asks.
//
// Status: connecting (first attempt, or port open and handshake running) → connected (device
// answered) → reconnecting (port lost or unopenable, retrying with backoff) or error (port open but
// the device misbehaves: no answer to the handshake, repeated timeouts; also retried) →
// disconnected (stopped).
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

namespace minder::hw {

enum class LinkStatus { disconnected, connecting, connected, reconnecting, error };

[[nodiscard]] const char* to_string(LinkStatus s);

struct LinkCounters {
  std::uint64_t bytes_in = 0;
  std::uint64_t bytes_out = 0;
  std::uint64_t messages_in = 0;
  std::uint64_t messages_out = 0;
  std::uint64_t discarded_bytes = 0;  // garbage, truncated or oversized input thrown away
  std::uint64_t timeouts = 0;
  std::uint64_t errors = 0;
  std::uint64_t reconnects = 0;
  std::uint64_t dropped_out = 0;      // outgoing messages dropped because the write queue was full
  std::uint64_t device_errors = 0;    // error replies from the device (e.g. VISCA syntax error)
};

// How a link retries: exponential backoff from `backoff_initial`, doubling up to `backoff_max`.
struct LinkParams {
  std::chrono::milliseconds backoff_initial{100};
  std::chrono::milliseconds backoff_max{2000};
  std::size_t max_queued_writes = 64;               // oldest dropped beyond this, counted in dropped_out
  std::chrono::milliseconds stop_flush_timeout{300};  // how long stop() waits for safe-state bytes
  std::chrono::milliseconds write_timeout{1000};      // a write stuck longer fails the link

  bool operator==(const LinkParams&) const = default;
};

struct LinkState {
  std::string name;    // "ptz", "laser", "motors", "sonar"
  std::string driver;  // "visca", "scip2", ...
  std::string port;    // device path
  LinkStatus status = LinkStatus::disconnected;
  std::string reason;  // why, when status is error or reconnecting
  std::optional<std::chrono::system_clock::time_point> last_message;
  LinkCounters counters;
};

}  // namespace minder::hw
