// minderd: parse the command line, build the App, serve until SIGINT/SIGTERM.
#include <minder/server/app.hpp>
#include <minder/server/command_line.hpp>
#include <minder/server/config_error.hpp>
#include <minder/server/log.hpp>
#include <minder/server/replay/replay_session.hpp>

#include <atomic>
#include <csignal>
#include <iostream>
#include <string>

#include <boost/asio/post.hpp>
#include <boost/asio/signal_set.hpp>

int main(int argc, char** argv) {
  using namespace minder::server;
  std::unique_ptr<App> app;
  // The App, for on_finished: set once it is built; App's threads, which call on_finished, end
  // within its destructor, while the object itself is still there.
  std::atomic<App*> built{nullptr};
  // SIGINT/SIGTERM and a finished recording or replay end up here, in a handler on the App's I/O
  // context (stop() waits for the core to drain: fine in a completion handler, never in a signal
  // handler).
  std::atomic<bool> stopping{false};
  const auto stop_once = [&built, &stopping](const std::string& why) {
    if (stopping.exchange(true)) return;
    MINDER_LOG(info, "main") << why;
    built.load()->stop();
  };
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
      nlohmann::json base = replay_config(*recording, nlohmann::json::object())->document;
      base.merge_patch(options.file_config);
      options.file_config = std::move(base);
      options.replay = std::move(recording);
      options.replay_pacing = cl.replay_fast ? minder::hw::ReplayPacing::as_fast_as_possible : minder::hw::ReplayPacing::recorded;
    }
    if (cl.record) options.record = RecordOptions{*cl.record, cl.record_format, 95, cl.record_frames};
    // Stop as if signalled, from a handler on the App's I/O context like the signals' (any thread may report it).
    options.on_finished = [&built, &stop_once] {
      if (App* a = built.load()) boost::asio::post(a->executor(), [&stop_once] { stop_once("recording or replay finished"); });
    };
    options.cli_config = cl.config_layer;
    const nlohmann::json& dd = cl.config_layer.contains("data_dir") ? cl.config_layer["data_dir"]
                                                                      : options.file_config.value("data_dir", nlohmann::json());
    options.data_dir = dd.is_string() ? std::filesystem::path(dd.get<std::string>()) : default_data_dir();
    std::error_code ec;
    std::filesystem::create_directories(options.data_dir, ec);
    if (ec) throw ConfigError("data_dir", "cannot create " + options.data_dir.string() + ": " + ec.message());
    app = std::make_unique<App>(std::move(options));
    built = app.get();
  } catch (const ConfigError& e) {
    std::cerr << "minderd: invalid configuration: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "minderd: cannot start: " << e.what() << "\n";
    return 1;
  }

  try {
    boost::asio::signal_set signals(app->executor(), SIGINT, SIGTERM);
    signals.async_wait([&stop_once](const boost::system::error_code& ec, int sig) {
      if (!ec) stop_once("signal " + std::to_string(sig) + " received");
    });
    std::signal(SIGPIPE, SIG_IGN);
    app->start();
    app->run();  // until stop() has stopped the I/O context
  } catch (const std::exception& e) {
    std::cerr << "minderd: " << e.what() << "\n";
    return 1;
  }
  app.reset();
  MINDER_LOG(info, "main") << "stopped";
  return 0;
}
