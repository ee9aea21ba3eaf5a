// The bridge's topic names, all under <prefix>/<robot_id>/, and Home Assistant's discovery
// topics <discovery_prefix>/<component>/<node>/<object>/config. Pure value; thread-safe.
#pragma once

#include <minder/mqtt/bridge_params.hpp>

#include <cstdint>
#include <string>

namespace minder::mqtt {

struct Topics {
  explicit Topics(const BridgeParams& p);

  std::string base;          // <prefix>/<robot_id>
  std::string availability;  // retained "online"; the will and a clean stop leave "offline"
  std::string events;
  std::string state;         // retained
  std::string tracks;
  std::string commands;      // <base>/cmd/# (subscription filter)
  std::string node;          // Home Assistant node id: minder_<robot_id>, [A-Za-z0-9_-] only
  std::string discovery_prefix;

  [[nodiscard]] std::string command(const std::string& name) const { return base + "/cmd/" + name; }
  [[nodiscard]] std::string reply(const std::string& name) const { return base + "/reply/" + name; }
  [[nodiscard]] std::string person(std::int64_t id) const { return base + "/people/" + std::to_string(id); }
  [[nodiscard]] std::string discovery(const std::string& component, const std::string& object) const {
    return discovery_prefix + "/" + component + "/" + node + "/" + object + "/config";
  }
};

}  // namespace minder::mqtt
