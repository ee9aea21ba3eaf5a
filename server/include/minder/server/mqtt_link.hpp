// The MQTT bridge as the App runs it: built from the "mqtt" config section (none while mqtt.url
// is null), rebuilt when the section changes, fed every stream message the WebSocket sessions
// get, and given the App's control and gallery as command and people hooks.
//
// Thread-safety: every member is thread-safe. on_stream() never blocks (bridge.hpp);
// configure() and stop() block for the old bridge's shutdown (about a second at most), so they
// run on the control strand or at shutdown, never on the perception path.
#pragma once

#include <minder/api/broadcaster.hpp>
#include <minder/common/shared_holder.hpp>
#include <minder/mqtt/bridge.hpp>
#include <minder/server/metrics.hpp>

#include <nlohmann/json.hpp>

#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>

namespace minder::server {

class ControlLoop;
namespace gallery {
class Gallery;
}

struct MqttServices {
  std::function<std::shared_ptr<ControlLoop>()> control;  // null while there is no robot control
  std::function<bool(int)> track_alive;
  std::function<void(std::optional<int>)> set_follow_track;
  gallery::Gallery* gallery = nullptr;                    // the enrolled people; outlives the link
};

class MqttLink {
 public:
  explicit MqttLink(MqttServices services) : services_(std::move(services)) {}
  ~MqttLink() { stop(); }
  MqttLink(const MqttLink&) = delete;
  MqttLink& operator=(const MqttLink&) = delete;

  // Stops the current bridge and starts one with `params` (none for nullopt: mqtt.url is null).
  // Throws ConfigError("mqtt") when libmosquitto refuses an option; the caller logs it on a change.
  void configure(const std::optional<mqtt::BridgeParams>& params);
  void on_stream(const api::StreamMessage& m);
  void stop();
  [[nodiscard]] MqttMetrics metrics() const;

 private:
  MqttServices services_;
  std::mutex configure_mutex_;  // one configure()/stop() at a time
  common::SharedHolder<mqtt::Bridge> bridge_;
  std::atomic<std::uint64_t> dropped_before_{0};  // drops of bridges already replaced
};

}  // namespace minder::server
