#include <minder/server/audit_log.hpp>

#include <minder/server/log.hpp>

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace minder::server {

namespace {

bool starts_with(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

}  // namespace

AuditLog::AuditLog(const std::filesystem::path& file, std::size_t capacity) : path_(file), recent_(capacity) {
  std::error_code ignored;  // opening the file below reports what went wrong
  if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path(), ignored);
  bool torn_end = false;
  {
    std::ifstream in(file);
    std::string line;
    while (std::getline(in, line)) {
      torn_end = in.eof();  // the last line had no newline
      auto entry = nlohmann::json::parse(line, nullptr, false);
      // A line torn by a power loss or a full disk is skipped; the rest stays readable.
      if (!entry.is_discarded() && !torn_end) (void)recent_.append(std::move(entry));
    }
  }
  fd_ = ::open(file.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0600);
  if (fd_ < 0) throw std::runtime_error("cannot open the audit log " + file.string() + ": " + std::strerror(errno));
  // A torn last line is ended, so the next entry starts a line of its own.
  if (torn_end && ::write(fd_, "\n", 1) != 1)
    throw std::runtime_error("cannot write to the audit log " + file.string() + ": " + std::strerror(errno));
}

AuditLog::~AuditLog() {
  if (fd_ >= 0) ::close(fd_);
}

bool AuditLog::audited(const api::AnsweredRequest& r) {
  using api::http::verb;
  if (r.method == verb::get || r.method == verb::head || r.method == verb::options) return false;
  if (r.status == 401 || r.status == 403 || r.status == 429) return false;
  return starts_with(r.route, "/api/v1/people") || r.route == "/api/v1/master" || r.route == "/api/v1/config" ||
         r.route == "/api/v1/tracks/{id}/identity";
}

void AuditLog::record(const api::AnsweredRequest& r) {
  if (!audited(r)) return;
  nlohmann::json entry = {{"time", utc_timestamp()},
                          {"role", api::to_string(r.caller.role)},
                          {"token", r.caller.fingerprint ? nlohmann::json(*r.caller.fingerprint) : nlohmann::json(nullptr)},
                          {"method", std::string(api::http::to_string(r.method))},
                          {"path", r.path},
                          {"status", r.status}};
  const std::string line = entry.dump() + "\n";
  std::lock_guard lock(write_mutex_);
  if (::write(fd_, line.data(), line.size()) != static_cast<ssize_t>(line.size()))
    MINDER_LOG(error, "audit") << "could not append to " << path_.string() << ": " << std::strerror(errno);
  (void)recent_.append(std::move(entry));
}

}  // namespace minder::server
