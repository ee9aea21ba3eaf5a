// The minderd executable as a child process serving on 127.0.0.1, for `minder-eval load`: the
// server measured is the real program in its own process, so its RSS is the server's alone and
// the load generator's CPU is not the server's.
//
// The child's stdout and stderr go to a log file in `work_dir` (never a pipe, which would block
// the server once full). Start-up waits for its "listening on http://127.0.0.1:PORT" line; when
// it exits first, its exit code and the log's last line are the error (exit 2 = a config error,
// thrown as ConfigRefused so the caller can report it as bad input). Not thread-safe, except
// rss_mb(), which any thread may call.
#pragma once

#include <boost/asio/ip/tcp.hpp>

#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace minder::eval::load {

struct ConfigRefused : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class MinderdChild {
 public:
  // Starts `binary` with `args` plus --listen 127.0.0.1:0; throws ConfigRefused (exit 2) or
  // std::runtime_error (any other exit, or no listening line within `timeout`).
  MinderdChild(const std::filesystem::path& binary, const std::vector<std::string>& args,
               const std::filesystem::path& work_dir, std::chrono::seconds timeout = std::chrono::seconds(120));
  ~MinderdChild();  // SIGKILL if still running
  MinderdChild(const MinderdChild&) = delete;
  MinderdChild& operator=(const MinderdChild&) = delete;

  [[nodiscard]] boost::asio::ip::tcp::endpoint endpoint() const { return endpoint_; }
  [[nodiscard]] pid_t pid() const { return pid_; }
  // VmRSS of the child in MiB; nullopt once it is gone.
  [[nodiscard]] std::optional<double> rss_mb() const;
  // SIGTERM, then waits up to `timeout` (SIGKILL after it); the exit code, 128+signal if killed.
  int stop(std::chrono::seconds timeout = std::chrono::seconds(20));
  // The log's last `lines` lines, for error reports.
  [[nodiscard]] std::string log_tail(std::size_t lines = 5) const;

 private:
  std::optional<int> reap(bool block);

  std::filesystem::path log_;
  pid_t pid_ = -1;
  std::optional<int> exit_code_;
  boost::asio::ip::tcp::endpoint endpoint_;
};

// minderd beside the running executable (/proc/self/exe), as the build and install put them.
[[nodiscard]] std::filesystem::path minderd_beside_self();

}  // namespace minder::eval::load
