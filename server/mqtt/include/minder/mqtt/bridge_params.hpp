// What the MQTT bridge publishes and accepts (config section "mqtt", read by the server).
#pragma once

#include <minder/mqtt/client.hpp>

#include <string>

namespace minder::mqtt {

struct BridgeTopics {
  bool events = true;     // <base>/events
  bool state = true;      // <base>/state (retained) and <base>/people/<id> (retained)
  bool tracks = false;    // <base>/tracks, at most tracks_max_hz
  bool discovery = true;  // Home Assistant discovery under discovery_prefix

  bool operator==(const BridgeTopics&) const = default;
};

struct BridgeParams {
  std::string robot_id;            // one topic level: no '/', '+', '#'
  std::string prefix = "minder";   // topics live under <prefix>/<robot_id>/
  bool commands = false;           // mode and follow commands; e-stop is always accepted
  int qos = 1;                     // events, state, replies and discovery; tracks use 0
  BridgeTopics topics;
  double tracks_max_hz = 2.0;
  double away_after_s = 300.0;     // a person not seen for this long is "away"
  std::string discovery_prefix = "homeassistant";
  ClientParams client;             // broker, credentials, TLS, queue; will and id are set by the bridge

  bool operator==(const BridgeParams&) const = default;
};

}  // namespace minder::mqtt
