// The health of one device link, as every driver reports it. A plain value: drivers keep one on
// their strand and hand out copies (snapshots) to any thread that asks.
#pragma once

#include <chrono>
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
