// The audit log: who changed the household's data or the config, what, when, and how it ended.
// One JSON object per line in an append-only file (DATA_DIR/audit.jsonl):
//   {"time":"2026-05-01T12:00:00.123Z","role":"write","token":"1a2b3c4d","method":"POST",
//    "path":"/api/v1/people","status":201}
// "role" is the caller's (none, read, write), "token" the fingerprint of the token it sent
// (api::token_fingerprint; null without one) — never the token. Audited: every answered
// change (not GET) of people, samples, the master, track identities and the config; requests
// refused for their token (401, 403) or rate (429) change nothing and are only counted in
// /metrics. Each line goes out in one write(2) on a file opened O_APPEND, so a crash of the
// process leaves whole lines only.
//
// The newest entries are also kept in memory (an EventLog ring; an entry's event_id is its
// position among the file's whole lines), read back from the file at start. A torn line (power
// loss, full disk) is skipped, and a torn last line ended before the next entry is appended.
//
// Thread-safe.
#pragma once

#include <minder/api/http_server.hpp>
#include <minder/server/event_log.hpp>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <mutex>

namespace minder::server {

class AuditLog {
 public:
  // Opens (creates) the file; throws std::runtime_error naming it when it cannot be opened.
  explicit AuditLog(const std::filesystem::path& file, std::size_t capacity = 1000);
  ~AuditLog();
  AuditLog(const AuditLog&) = delete;
  AuditLog& operator=(const AuditLog&) = delete;

  [[nodiscard]] static bool audited(const api::AnsweredRequest& r);
  // Appends the entry of an audited request (a no-op for others); a failed write is logged and
  // the entry kept in memory.
  void record(const api::AnsweredRequest& r);
  // The EventLog page of entries after `since`: {"events":[…],"next","dropped"}.
  [[nodiscard]] nlohmann::json since(std::uint64_t since) const { return recent_.since(since); }

 private:
  std::filesystem::path path_;
  int fd_ = -1;
  std::mutex write_mutex_;  // keeps the file's line order and the ring's ids the same
  EventLog recent_;
};

}  // namespace minder::server
