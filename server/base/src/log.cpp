#include <minder/server/log.hpp>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <mutex>

namespace minder::server {
namespace {

std::atomic<LogLevel> g_level{LogLevel::info};
std::mutex g_write_mutex;

const char* name_of(LogLevel l) {
  switch (l) {
    case LogLevel::trace: return "trace";
    case LogLevel::debug: return "debug";
    case LogLevel::info: return "info";
    case LogLevel::warn: return "warn";
    case LogLevel::error: return "error";
    case LogLevel::off: return "off";
  }
  return "?";
}

}  // namespace

std::optional<LogLevel> parse_log_level(std::string_view s) {
  for (auto l : {LogLevel::trace, LogLevel::debug, LogLevel::info, LogLevel::warn, LogLevel::error,
                 LogLevel::off})
    if (s == name_of(l)) return l;
  return std::nullopt;
}

void set_log_level(LogLevel level) { g_level.store(level); }

bool log_enabled(LogLevel level) { return level != LogLevel::off && level >= g_level.load(); }

std::string utc_timestamp() {
  const auto now = std::chrono::system_clock::now();
  const std::time_t secs = std::chrono::system_clock::to_time_t(now);
  const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000;
  std::tm tm{};
  gmtime_r(&secs, &tm);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%S", &tm);
  char out[40];
  std::snprintf(out, sizeof out, "%s.%03dZ", stamp, static_cast<int>(ms));
  return out;
}

void log_line(LogLevel level, std::string_view component, std::string_view message) {
  const std::string stamp = utc_timestamp();
  // One fprintf under a mutex keeps lines from different threads whole.
  std::lock_guard lock(g_write_mutex);
  std::fprintf(stderr, "%s %-5s [%.*s] %.*s\n", stamp.c_str(), name_of(level), static_cast<int>(component.size()),
               component.data(), static_cast<int>(message.size()), message.data());
}

}  // namespace minder::server
