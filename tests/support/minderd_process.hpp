// The real minderd executable as a child process on 127.0.0.1:0 with a given data directory: its
// HTTP port read from its "listening on" line, for tests that kill it (SIGKILL) and start it again
// on the same data. Test defaults: a synthetic source unless `args` names another, attention and
// eye alignment off (no landmark model to load). Not thread-safe.
#pragma once

#include "support/child_process.hpp"
#include "support/project_binaries.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <memory>
#include <regex>
#include <string>
#include <vector>

namespace minder::test {

class MinderdProcess {
 public:
  // Starts minderd; started() says whether it is serving (err() says why not).
  MinderdProcess(const std::filesystem::path& data_dir, const std::vector<std::string>& args = {}) {
    config_ = data_dir.parent_path() / (data_dir.filename().string() + "-test-config.json");
    const auto& config = config_;
    std::ofstream(config) << nlohmann::json{{"attention", {{"enabled", false}}},
                                            {"recognition", {{"normalize", {{"align_eyes", false}}}}}}
                                 .dump();
    std::vector<std::string> argv = {minder::test::kMinderd, "--listen", "127.0.0.1:0",
                                     "--data-dir", data_dir.string(), "--config", config.string()};
    bool has_source = false;
    for (const auto& a : args) has_source = has_source || a == "--source";
    if (!has_source) argv.insert(argv.end(), {"--source", "synthetic?width=160&height=120&fps=30"});
    argv.insert(argv.end(), args.begin(), args.end());
    process_ = std::make_unique<ChildProcess>(argv);
    if (!process_->wait_for_stderr("listening on http://", std::chrono::seconds(60))) return;
    std::smatch m;
    const std::string err = process_->err();
    if (std::regex_search(err, m, std::regex(R"(listening on http://127\.0\.0\.1:(\d+))")))
      port_ = static_cast<unsigned short>(std::stoi(m[1].str()));
  }

  ~MinderdProcess() {
    process_.reset();
    std::error_code ec;
    std::filesystem::remove(config_, ec);
  }
  MinderdProcess(const MinderdProcess&) = delete;
  MinderdProcess& operator=(const MinderdProcess&) = delete;

  [[nodiscard]] bool started() const { return port_ != 0; }
  [[nodiscard]] unsigned short port() const { return port_; }
  [[nodiscard]] ChildProcess& process() { return *process_; }
  [[nodiscard]] const std::string& err() const { return process_->err(); }

  // kill -9, and waits until it is gone. Returns whether it died of the signal.
  bool kill9() {
    process_->signal(SIGKILL);
    const auto status = process_->wait(std::chrono::seconds(10));
    return status && *status == 128 + SIGKILL;
  }

 private:
  std::filesystem::path config_;  // the test defaults, beside the data directory
  std::unique_ptr<ChildProcess> process_;
  unsigned short port_ = 0;
};

}  // namespace minder::test
