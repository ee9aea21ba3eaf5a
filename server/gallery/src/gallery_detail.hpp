// Internal: what the files implementing Gallery share: SQLite statement and transaction
// wrappers, the sample checks and encoding, the timestamp format. Not thread-safe on their own:
// Gallery's mutex guards the connection they use.
#pragma once

#include <minder/server/gallery/gallery.hpp>

#include <sqlite3.h>

#include <chrono>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace minder::server::gallery::detail {

using Kind = GalleryError::Kind;

// The kind of a failure from SQLite's last error on `db`: a full disk and a data directory that
// cannot be written are told apart from other failures, so the API can say which.
[[nodiscard]] inline Kind storage_kind(sqlite3* db) {
  switch (sqlite3_errcode(db) & 0xff) {
    case SQLITE_FULL: return Kind::storage_full;
    case SQLITE_READONLY:
    case SQLITE_IOERR:
    case SQLITE_CANTOPEN:
    case SQLITE_PERM: return Kind::storage_unavailable;
    default: return Kind::storage;
  }
}

// One prepared statement; throws GalleryError(storage…) on SQLite failures.
class Statement {
 public:
  Statement(sqlite3* db, const char* sql) : db_(db) {
    if (sqlite3_prepare_v2(db, sql, -1, &stmt_, nullptr) != SQLITE_OK) fail("prepare");
  }
  ~Statement() { sqlite3_finalize(stmt_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  Statement& bind(int i, std::int64_t v) { return check(sqlite3_bind_int64(stmt_, i, v)); }
  Statement& bind(int i, std::string_view v) {
    return check(sqlite3_bind_text(stmt_, i, v.data(), static_cast<int>(v.size()), SQLITE_TRANSIENT));
  }
  Statement& bind_blob(int i, std::string_view v) {
    return check(sqlite3_bind_blob(stmt_, i, v.data(), static_cast<int>(v.size()), SQLITE_TRANSIENT));
  }
  // true while a row is available; constraint violations become conflicts.
  bool step() {
    const int rc = sqlite3_step(stmt_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    if ((rc & 0xff) == SQLITE_CONSTRAINT) throw GalleryError(Kind::conflict, sqlite3_errmsg(db_));
    fail("step");
  }
  std::int64_t integer(int col) const { return sqlite3_column_int64(stmt_, col); }
  std::string text(int col) const {
    const auto* p = reinterpret_cast<const char*>(sqlite3_column_blob(stmt_, col));
    return p ? std::string(p, static_cast<std::size_t>(sqlite3_column_bytes(stmt_, col))) : std::string();
  }

 private:
  Statement& check(int rc) {
    if (rc != SQLITE_OK) fail("bind");
    return *this;
  }
  [[noreturn]] void fail(const char* what) const {
    throw GalleryError(storage_kind(db_), std::string("gallery ") + what + ": " + sqlite3_errmsg(db_));
  }
  sqlite3* db_;
  sqlite3_stmt* stmt_ = nullptr;
};

// BEGIN IMMEDIATE ... COMMIT, rolled back unless commit() ran.
class Transaction {
 public:
  explicit Transaction(sqlite3* db) : db_(db) { run("BEGIN IMMEDIATE"); }
  ~Transaction() {
    if (!done_) sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
  }
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;
  void commit() {
    run("COMMIT");
    done_ = true;
  }

 private:
  void run(const char* sql) {
    if (sqlite3_exec(db_, sql, nullptr, nullptr, nullptr) != SQLITE_OK)
      throw GalleryError(storage_kind(db_), std::string("gallery ") + sql + ": " + sqlite3_errmsg(db_));
  }
  sqlite3* db_;
  bool done_ = false;
};

// The image and content type that `sql` (two ? parameters, bound to a and b) selects, or
// GalleryError(not_found, missing).
[[nodiscard]] SampleImage image_row(sqlite3* db, const char* sql, std::int64_t a, std::int64_t b, const std::string& missing);

// Each sample's crop as PNG bytes, after checking the sample (GalleryError invalid otherwise).
[[nodiscard]] std::vector<std::string> encoded_crops(const std::vector<NewSample>& samples);

// A stored PNG crop as an 8-bit grey image; empty when it does not decode.
[[nodiscard]] cv::Mat decoded_crop(const std::string& png);

// ISO 8601 UTC with milliseconds, fixed width ("2026-01-02T03:04:05.678Z"), so text order is
// time order; the format of the schema's strftime defaults.
[[nodiscard]] std::string iso_utc(std::chrono::system_clock::time_point t);

}  // namespace minder::server::gallery::detail
