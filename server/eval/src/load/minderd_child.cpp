#include <minder/eval/load/minderd_child.hpp>

#include <minder/eval/rss.hpp>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <deque>
#include <fstream>
#include <regex>
#include <sstream>
#include <thread>

namespace minder::eval::load {

namespace {

int exit_code_of(int status) { return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status); }

std::string read_all(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

MinderdChild::MinderdChild(const std::filesystem::path& binary, const std::vector<std::string>& args,
                           const std::filesystem::path& work_dir, std::chrono::seconds timeout)
    : log_(work_dir / "minderd.log") {
  if (::access(binary.c_str(), X_OK) != 0) throw std::runtime_error("cannot run minderd at " + binary.string());
  std::vector<std::string> argv{binary.string()};
  argv.insert(argv.end(), args.begin(), args.end());
  argv.insert(argv.end(), {"--listen", "127.0.0.1:0"});
  const int log_fd = ::open(log_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (log_fd < 0) throw std::runtime_error("cannot create " + log_.string());
  pid_ = ::fork();
  if (pid_ < 0) {
    ::close(log_fd);
    throw std::runtime_error("fork failed");
  }
  if (pid_ == 0) {
    ::dup2(log_fd, 1);
    ::dup2(log_fd, 2);
    std::vector<char*> c_args;
    for (auto& a : argv) c_args.push_back(a.data());
    c_args.push_back(nullptr);
    ::execv(c_args[0], c_args.data());
    ::_exit(127);
  }
  ::close(log_fd);
  const std::regex listening(R"(listening on http://127\.0\.0\.1:(\d+))");
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    std::smatch m;
    const std::string text = read_all(log_);
    if (std::regex_search(text, m, listening)) {
      endpoint_ = {boost::asio::ip::make_address("127.0.0.1"), static_cast<unsigned short>(std::stoi(m[1].str()))};
      return;
    }
    if (const auto code = reap(false)) {
      const std::string why = "minderd exited " + std::to_string(*code) + ": " + log_tail(3);
      if (*code == 2) throw ConfigRefused(why);
      throw std::runtime_error(why);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  stop(std::chrono::seconds(5));
  throw std::runtime_error("minderd did not start listening within " + std::to_string(timeout.count()) + " s: " + log_tail(3));
}

MinderdChild::~MinderdChild() {
  if (!exit_code_) {
    ::kill(pid_, SIGKILL);
    (void)reap(true);
  }
}

std::optional<int> MinderdChild::reap(bool block) {
  if (exit_code_) return exit_code_;
  int status = 0;
  const pid_t r = ::waitpid(pid_, &status, block ? 0 : WNOHANG);
  if (r == pid_) exit_code_ = exit_code_of(status);
  return exit_code_;
}

std::optional<double> MinderdChild::rss_mb() const { return vm_rss_mb("/proc/" + std::to_string(pid_) + "/status"); }

int MinderdChild::stop(std::chrono::seconds timeout) {
  if (exit_code_) return *exit_code_;
  ::kill(pid_, SIGTERM);
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    if (const auto code = reap(false)) return *code;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ::kill(pid_, SIGKILL);
  return *reap(true);
}

std::string MinderdChild::log_tail(std::size_t lines) const {
  std::ifstream in(log_);
  std::deque<std::string> tail;
  for (std::string line; std::getline(in, line);) {
    tail.push_back(line);
    if (tail.size() > lines) tail.pop_front();
  }
  std::string out;
  for (const auto& l : tail) out += (out.empty() ? "" : " | ") + l;
  return out;
}

std::filesystem::path minderd_beside_self() {
  std::error_code ec;
  const auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::path("minderd") : self.parent_path() / "minderd";
}

}  // namespace minder::eval::load
