// The MQTT bridge: minderd's stream messages (the same JSON the WebSocket clients get) on a
// broker, Home Assistant discovery, and commands.
//
// Published under <prefix>/<robot_id>/ (Topics):
//   availability  retained "online"; "offline" as the last-will and on a clean stop
//   events        every `events` stream message, as is
//   state         retained Presence::state(), whenever it changes
//   people/<id>   retained Presence::person_state() of each enrolled person, when it changes
//   tracks        the `tracks` stream message, at most tracks_max_hz (topics.tracks)
//   reply/<name>  the answer to a command on cmd/<name> (commands.hpp)
// Discovery (topics.discovery): discovery.hpp; a person no longer enrolled gets an empty
// retained config (Home Assistant removes the entity) and an empty retained people/<id>.
// After every (re)connect the retained state, the people and the discovery configs are
// published again, so a broker that lost its store is whole again.
//
// Threads: on_stream() is called on the producer's thread (the perception strand) and only
// copies a shared pointer into a bounded queue (kInputLimit, oldest dropped and counted); the
// bridge's worker thread parses, derives the state and publishes through the Client, whose
// network thread does the I/O (client.hpp). Commands are run on the network thread, through
// hooks that must be thread-safe. Every public member is thread-safe.
#pragma once

#include <minder/mqtt/bridge_params.hpp>
#include <minder/mqtt/commands.hpp>
#include <minder/mqtt/presence.hpp>

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace minder::mqtt {

struct BridgeHooks {
  CommandHooks commands;
  // The enrolled people, polled every few seconds; nullopt = unknown now (keep the last list).
  std::function<std::optional<std::vector<Person>>()> people;
  std::function<void(const std::string&)> log;       // connection changes, once each
  std::string version;                               // for Home Assistant's device
};

struct BridgeCounters {
  ClientCounters client;
  std::uint64_t input_dropped = 0;  // stream messages the worker did not keep up with
};

class Bridge {
 public:
  static constexpr std::size_t kInputLimit = 256;

  // Throws std::runtime_error when the client options are refused (client.hpp).
  Bridge(BridgeParams params, BridgeHooks hooks);
  ~Bridge();
  Bridge(const Bridge&) = delete;
  Bridge& operator=(const Bridge&) = delete;

  void start();
  // A stream message (`topic` as the Broadcaster's: "tracks", "control", "events", …).
  void on_stream(const std::string& topic, std::shared_ptr<const std::string> json);
  // Publishes "offline", disconnects and joins both threads.
  void stop();

  [[nodiscard]] BridgeCounters counters() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace minder::mqtt
