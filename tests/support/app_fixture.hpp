// A real minderd (the App) on 127.0.0.1:0 in this process, serving on a background thread, with
// a fresh data directory. The config layer given is merged over test defaults (synthetic
// 160x120 source, quiet logs, attention and eye alignment off so the 100 MB landmark model is not
// loaded by tests that do not need it).
#pragma once

#include <minder/server/app.hpp>

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <thread>

namespace minder::test {

class RunningApp {
 public:
  explicit RunningApp(nlohmann::json config = nlohmann::json::object(),
                      std::optional<std::filesystem::path> data_dir = std::nullopt) {
    static std::atomic<int> counter{0};
    owns_dir_ = !data_dir;
    dir_ = data_dir.value_or(std::filesystem::temp_directory_path() /
                             ("minder-app-" + std::to_string(::getpid()) + "-" + std::to_string(counter++)));
    std::filesystem::create_directories(dir_);
    // No rate limit unless a test sets one: tests poll in tight loops.
    nlohmann::json layer = {{"api", {{"listen", "127.0.0.1:0"}, {"rate_limit_per_s", 0}}},
                            {"source", {{"spec", "synthetic?width=160&height=120&fps=30"}}},
                            {"attention", {{"enabled", false}}},
                            {"recognition", {{"normalize", {{"align_eyes", false}}}}},
                            {"log_level", "warn"}};
    layer.merge_patch(config);
    server::AppOptions o;
    o.cli_config = layer;
    o.data_dir = dir_;
    app_ = std::make_unique<server::App>(std::move(o));
    app_->start();
    thread_ = std::thread([this] { app_->run(); });
  }
  ~RunningApp() {
    stop();
    if (owns_dir_) std::filesystem::remove_all(dir_);
  }
  void stop() {
    if (!app_) return;
    app_->stop();
    thread_.join();
    app_.reset();
  }
  [[nodiscard]] unsigned short port() const { return app_->endpoint().port(); }
  [[nodiscard]] const std::filesystem::path& data_dir() const { return dir_; }
  server::App& app() { return *app_; }

 private:
  std::filesystem::path dir_;
  bool owns_dir_ = true;
  std::unique_ptr<server::App> app_;
  std::thread thread_;
};

}  // namespace minder::test
