// A real Mosquitto broker (Debian's `mosquitto`, installed by scripts/setup.sh) on a free
// loopback port, with its config in a temporary directory: anonymous access, no persistence.
// With Listeners::plain_and_tls it also has a TLS listener (tls_port()) whose certificate,
// for 127.0.0.1 and self-signed, is made by openssl at construction (ca_file() is it).
// pause() makes it a stalled broker; restart() kills it (SIGKILL: the broker loses every
// retained message, as a crashed broker without persistence does) and starts it again on the
// same ports. Tests begin with MINDER_SKIP_WITHOUT_MOSQUITTO(). Not thread-safe.
#pragma once

#include "support/child_process.hpp"

#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>

#define MINDER_SKIP_WITHOUT_MOSQUITTO()                  \
  if (!::minder::test::MosquittoBroker::available()) \
  GTEST_SKIP() << "mosquitto is not installed (scripts/setup.sh)"

namespace minder::test {

class MosquittoBroker {
 public:
  static constexpr const char* kBinary = "/usr/sbin/mosquitto";
  [[nodiscard]] static bool available() { return std::filesystem::exists(kBinary); }

  enum class Listeners { plain, plain_and_tls };
  [[nodiscard]] static bool tls_available() { return available() && std::filesystem::exists("/usr/bin/openssl"); }

  explicit MosquittoBroker(Listeners listeners = Listeners::plain) : port_(free_port()) {
    static int counter = 0;
    dir_ = std::filesystem::temp_directory_path() /
           ("minder-mosquitto-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    std::filesystem::create_directories(dir_);
    std::ofstream conf(dir_ / "mosquitto.conf");
    conf << "listener " << port_ << " 127.0.0.1\n"
         << "allow_anonymous true\n"
         << "persistence false\n"
         << "log_dest stderr\n";
    if (listeners == Listeners::plain_and_tls) {
      make_certificate();
      tls_port_ = free_port();
      conf << "listener " << tls_port_ << " 127.0.0.1\n"
           << "certfile " << ca_file() << "\n"
           << "keyfile " << (dir_ / "server.key").string() << "\n";
    }
    conf.close();
    start();
  }
  ~MosquittoBroker() {
    process_.reset();
    std::filesystem::remove_all(dir_);
  }

  [[nodiscard]] int port() const { return port_; }
  [[nodiscard]] std::string url() const { return "mqtt://127.0.0.1:" + std::to_string(port_); }
  [[nodiscard]] int tls_port() const { return tls_port_; }
  [[nodiscard]] std::string ca_file() const { return (dir_ / "server.pem").string(); }

  void kill() { process_.reset(); }  // ChildProcess' destructor sends SIGKILL and reaps
  void start() {
    process_ = std::make_unique<ChildProcess>(std::vector<std::string>{kBinary, "-c", (dir_ / "mosquitto.conf").string()});
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (!accepts()) {
      if (std::chrono::steady_clock::now() > end) throw std::runtime_error("mosquitto did not start: " + process_->err());
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }
  // SIGSTOP / SIGCONT: a broker that keeps its connections but stops reading them.
  void pause() { process_->signal(SIGSTOP); }
  void resume() { process_->signal(SIGCONT); }
  void restart() {
    kill();
    start();
  }

 private:
  void make_certificate() {
    ChildProcess openssl({"/usr/bin/openssl", "req", "-x509", "-newkey", "rsa:2048", "-nodes", "-days", "1", "-subj",
                          "/CN=127.0.0.1", "-addext", "subjectAltName=IP:127.0.0.1", "-keyout",
                          (dir_ / "server.key").string(), "-out", ca_file()});
    if (openssl.wait(std::chrono::seconds(60)) != 0) throw std::runtime_error("openssl failed: " + openssl.err());
    // The broker may drop root for its own user before it reads the key.
    std::filesystem::permissions(dir_ / "server.key", std::filesystem::perms::owner_read | std::filesystem::perms::others_read |
                                                          std::filesystem::perms::group_read);
  }
  static int free_port() {
    const int s = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t len = sizeof a;
    if (::bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 || ::getsockname(s, reinterpret_cast<sockaddr*>(&a), &len) != 0)
      throw std::runtime_error("no free port");
    ::close(s);
    return ntohs(a.sin_port);
  }
  bool accepts() const {
    const int s = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<std::uint16_t>(port_));
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    const bool ok = ::connect(s, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
    ::close(s);
    return ok;
  }

  int port_;
  int tls_port_ = 0;
  std::filesystem::path dir_;
  std::unique_ptr<ChildProcess> process_;
};

}  // namespace minder::test
