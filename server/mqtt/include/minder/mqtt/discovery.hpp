// Home Assistant MQTT discovery: the retained config messages that make a robot one device
// with a "master present" binary sensor, a control-state sensor, an e-stop button and one
// presence sensor (home / away, last seen as an attribute) per enrolled person. Every entity
// reads <base>/availability. An empty retained config removes an entity. Pure; thread-safe.
#pragma once

#include <minder/mqtt/client.hpp>
#include <minder/mqtt/presence.hpp>
#include <minder/mqtt/topics.hpp>

#include <string>
#include <vector>

namespace minder::mqtt {

// The robot's own entities (master present, control state, e-stop button).
[[nodiscard]] std::vector<Message> robot_discovery(const Topics& t, const std::string& robot_id,
                                                   const std::string& version, int qos);
[[nodiscard]] Message person_discovery(const Topics& t, const std::string& robot_id, const std::string& version,
                                       const Person& p, int qos);
// The empty retained config that deletes a person's entity.
[[nodiscard]] Message person_removal(const Topics& t, std::int64_t person_id, int qos);

}  // namespace minder::mqtt
