// minderd: parse the command line, build the App, serve until SIGINT/SIGTERM.
#include <minder/server/app.hpp>
#include <minder/server/command_line.hpp>
#include <minder/server/config_error.hpp>
#include <minder/server/log.hpp>
#include <minder/server/replay/replay_session.hpp>

#include <csignal>
#include <iostream>
#include <thread>

namespace {

// Signals are turned into a stop() on a plain thread: stop() waits for the core to drain, which
// must not happen inside a signal handler.
std::atomic<int> g_signal{0};
extern "C" void on_signal(int sig) { g_signal.store(sig); }

}  // namespace

int main(int argc, char** argv) {
  using namespace minder::server;
  std::unique_ptr<App> app;
  try {
    const CommandLine cl = parse_command_line(std::vector<std::string>(argv + 1, argv + argc));
    if (cl.help) {
      std::cout << usage();
      return 0;
    }
    if (cl.version) {
      std::cout << "minderd " << MINDER_VERSION << "\n";
      return 0;
    }
    AppOptions options;
    if (cl.config_file) options.file_config = load_config_file(*cl.config_file);
    if (cl.replay) {
      // The recorded config is the base; a --config file and flags still override it.
      auto recording = std::make_shared<Recording>(open_recording(*cl.replay));
      nlohmann::json base = replay_config(*recording, nlohmann::json::object());
      base.merge_patch(options.file_config);
      options.file_config = std::move(base);
      options.replay = std::move(recording);
      options.replay_pacing = cl.replay_fast ? minder::hw::ReplayPacing::as_fast_as_possible : minder::hw::ReplayPacing::recorded;
    }
    if (cl.record) options.record = RecordOptions{*cl.record, cl.record_format, 95, cl.record_frames};
    options.on_finished = [] { g_signal.store(-2); };  // stop as if signalled
    options.cli_config = cl.config_layer;
    const nlohmann::json& dd = cl.config_layer.contains("data_dir") ? cl.config_layer["data_dir"]
                                                                      : options.file_config.value("data_dir", nlohmann::json());
    options.data_dir = dd.is_string() ? std::filesystem::path(dd.get<std::string>()) : default_data_dir();
    std::error_code ec;
    std::filesystem::create_directories(options.data_dir, ec);
    if (ec) throw ConfigError("data_dir", "cannot create " + options.data_dir.string() + ": " + ec.message());
    app = std::make_unique<App>(std::move(options));
  } catch (const ConfigError& e) {
    std::cerr << "minderd: invalid configuration: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "minderd: cannot start: " << e.what() << "\n";
    return 1;
  }

  try {
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    std::signal(SIGPIPE, SIG_IGN);
    app->start();
    std::thread watcher([&app] {
      while (g_signal.load() == 0) std::this_thread::sleep_for(std::chrono::milliseconds(50));
      if (g_signal.load() == -2) MINDER_LOG(info, "main") << "recording or replay finished";
      else MINDER_LOG(info, "main") << "signal " << g_signal.load() << " received";
      app->stop();
    });
    app->run();
    if (g_signal.load() == 0) g_signal.store(-1);  // run() ended by itself: release the watcher
    watcher.join();
  } catch (const std::exception& e) {
    std::cerr << "minderd: " << e.what() << "\n";
    return 1;
  }
  app.reset();
  MINDER_LOG(info, "main") << "stopped";
  return 0;
}
