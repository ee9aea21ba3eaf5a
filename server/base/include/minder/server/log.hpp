// Levelled, timestamped logging to stderr. Thread-safe: one line is written atomically.
// The level is global and may be changed at any time (config `log_level`, `--log-level`).
#pragma once

#include <optional>
#include <sstream>
#include <string>
#include <string_view>

namespace minder::server {

enum class LogLevel { trace, debug, info, warn, error, off };

[[nodiscard]] std::optional<LogLevel> parse_log_level(std::string_view s);
void set_log_level(LogLevel level);
[[nodiscard]] bool log_enabled(LogLevel level);
void log_line(LogLevel level, std::string_view component, std::string_view message);
// The current time, UTC, ISO 8601 with milliseconds: "2026-05-01T12:00:00.123Z".
[[nodiscard]] std::string utc_timestamp();

}  // namespace minder::server

// MINDER_LOG(info, "http") << "listening on " << ep;  — the stream is built only when enabled.
#define MINDER_LOG(level, component)                                                   \
  for (bool minder_log_once_ = ::minder::server::log_enabled(::minder::server::LogLevel::level); \
       minder_log_once_; minder_log_once_ = false)                                     \
  ::minder::server::detail::LogStream(::minder::server::LogLevel::level, component)

namespace minder::server::detail {

class LogStream {
 public:
  LogStream(LogLevel level, std::string_view component) : level_(level), component_(component) {}
  LogStream(const LogStream&) = delete;
  LogStream& operator=(const LogStream&) = delete;
  ~LogStream() { log_line(level_, component_, os_.str()); }
  template <class T>
  LogStream& operator<<(const T& v) {
    os_ << v;
    return *this;
  }

 private:
  LogLevel level_;
  std::string_view component_;
  std::ostringstream os_;
};

}  // namespace minder::server::detail
