#include <minder/mqtt/topics.hpp>

#include <cctype>

namespace minder::mqtt {

Topics::Topics(const BridgeParams& p)
    : base(p.prefix + "/" + p.robot_id),
      availability(base + "/availability"),
      events(base + "/events"),
      state(base + "/state"),
      tracks(base + "/tracks"),
      commands(base + "/cmd/#"),
      node("minder_"),
      discovery_prefix(p.discovery_prefix) {
  // Home Assistant accepts only these characters in a node id; a host name's dots become '_'.
  for (const char c : p.robot_id)
    node += std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' ? c : '_';
}

}  // namespace minder::mqtt
