// The composition root: builds every part from the config and wires them together.
//
//   capture thread ──submit──▶ PerceptionLoop (pool strand: Pipeline) ──▶ Broadcaster ──▶ WebSocket sessions
//                                                      │                         └──▶ MQTT bridge (its own threads; mqtt.url)
//                                                      └──▶ JPEG encoder strand (only when watched)
//   io_context threads: HTTP/WebSocket sessions, (later) serial device drivers
//
// Lifetime: construct (throws ConfigError / std::runtime_error on a bad start-up config or an
// endpoint that cannot be bound), start(), then run() blocks until stop() — callable from any
// thread, or from a handler on executor() such as minderd's signal_set — has shut everything down: capture stopped, the core
// drained, sessions closed, all within about two seconds.
#pragma once

#include <minder/api/router.hpp>
#include <minder/server/config/config_store.hpp>
#include <minder/server/metrics.hpp>

#include <boost/asio/any_io_executor.hpp>
#include <boost/asio/ip/tcp.hpp>

#include <filesystem>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include <minder/hardware/record/replay_byte_port.hpp>
#include <minder/server/record/session_recorder.hpp>
#include <minder/server/replay/recording.hpp>

namespace minder::server {

struct AppOptions {
  nlohmann::json file_config = nlohmann::json::object();  // --config FILE
  nlohmann::json cli_config = nlohmann::json::object();   // flags, as config keys
  std::filesystem::path data_dir;                         // exists and is writable
  std::optional<RecordOptions> record;                    // --record DIR: write a recording
  std::shared_ptr<const Recording> replay;                // --replay DIR: frames and devices from it
  hw::ReplayPacing replay_pacing = hw::ReplayPacing::recorded;
  // Called (from any thread) when a recording has its max_frames or a replay ran out of frames.
  std::function<void()> on_finished;
};

class App {
 public:
  explicit App(AppOptions options);
  ~App();
  App(const App&) = delete;
  App& operator=(const App&) = delete;

  void start();
  void run();
  void stop();

  [[nodiscard]] boost::asio::ip::tcp::endpoint endpoint() const;
  // The I/O context's executor, for handlers that belong with the server's I/O (minderd's
  // signal_set). Valid for the App's lifetime; its handlers run only while run() does.
  [[nodiscard]] boost::asio::any_io_executor executor();
  [[nodiscard]] ConfigStore& config();
  // Every REST route (the OpenAPI test compares them with the document).
  [[nodiscard]] std::vector<api::RouteInfo> routes() const;
  [[nodiscard]] const ServerMetrics& metrics() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// $XDG_DATA_HOME/minder, else $HOME/.local/share/minder, else ./minder-data.
[[nodiscard]] std::filesystem::path default_data_dir();

}  // namespace minder::server
