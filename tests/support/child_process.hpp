// Runs a program as a child process with its stdout and stderr captured through pipes, for
// tests of the real executables (exit codes, messages, signals). POSIX only; not thread-safe.
#pragma once

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace minder::test {

class ChildProcess {
 public:
  explicit ChildProcess(std::vector<std::string> argv) {
    int out[2], err[2];
    if (::pipe(out) != 0 || ::pipe(err) != 0) throw std::runtime_error("pipe failed");
    pid_ = ::fork();
    if (pid_ < 0) throw std::runtime_error("fork failed");
    if (pid_ == 0) {
      ::dup2(out[1], 1);
      ::dup2(err[1], 2);
      ::close(out[0]);
      ::close(err[0]);
      std::vector<char*> args;
      for (auto& a : argv) args.push_back(a.data());
      args.push_back(nullptr);
      ::execv(args[0], args.data());
      ::_exit(127);
    }
    ::close(out[1]);
    ::close(err[1]);
    out_ = out[0];
    err_ = err[0];
    ::fcntl(out_, F_SETFL, O_NONBLOCK);
    ::fcntl(err_, F_SETFL, O_NONBLOCK);
  }
  ~ChildProcess() {
    if (!status_) {
      ::kill(pid_, SIGKILL);
      (void)wait(std::chrono::seconds(5));
    }
    ::close(out_);
    ::close(err_);
  }

  // Collects output until `needle` appears on stderr (stdout) or the timeout passes; true if it appeared.
  bool wait_for_stderr(const std::string& needle, std::chrono::milliseconds timeout) {
    return wait_for(stderr_text_, needle, timeout);
  }
  bool wait_for_stdout(const std::string& needle, std::chrono::milliseconds timeout) {
    return wait_for(stdout_text_, needle, timeout);
  }

  // The exit status (WEXITSTATUS, or 128+signal), or nullopt if still running after `timeout`.
  std::optional<int> wait(std::chrono::milliseconds timeout) {
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (!status_ && std::chrono::steady_clock::now() < end) {
      pump(20);
      (void)exited();
    }
    pump(0);
    return status_;
  }

  void signal(int sig) { ::kill(pid_, sig); }
  [[nodiscard]] const std::string& out() const { return stdout_text_; }
  [[nodiscard]] const std::string& err() const { return stderr_text_; }

 private:
  bool wait_for(const std::string& text, const std::string& needle, std::chrono::milliseconds timeout) {
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < end) {
      pump(50);
      if (text.find(needle) != std::string::npos) return true;
      if (exited()) return text.find(needle) != std::string::npos;
    }
    return false;
  }
  bool exited() {
    if (status_) return true;
    int st = 0;
    if (::waitpid(pid_, &st, WNOHANG) == pid_) {
      status_ = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
      return true;
    }
    return false;
  }
  void pump(int ms) {
    pollfd fds[2] = {{out_, POLLIN, 0}, {err_, POLLIN, 0}};
    ::poll(fds, 2, ms);
    char buf[4096];
    for (auto [fd, text] : {std::pair{out_, &stdout_text_}, std::pair{err_, &stderr_text_}}) {
      ssize_t n;
      while ((n = ::read(fd, buf, sizeof buf)) > 0) text->append(buf, static_cast<std::size_t>(n));
    }
  }

  pid_t pid_ = -1;
  int out_ = -1, err_ = -1;
  std::optional<int> status_;
  std::string stdout_text_, stderr_text_;
};

}  // namespace minder::test
