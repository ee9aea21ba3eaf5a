// The broker address of mqtt.url: "mqtt://HOST[:PORT]" (plain TCP, port 1883 by default) or
// "mqtts://HOST[:PORT]" (TLS, 8883). HOST is a name, an IPv4 address or a bracketed IPv6 address.
// Pure; thread-safe.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace minder::mqtt {

struct BrokerUrl {
  bool tls = false;
  std::string host;
  int port = 1883;

  bool operator==(const BrokerUrl&) const = default;
};

// nullopt for anything else (another scheme, a path, a user part, a port outside 1-65535).
[[nodiscard]] std::optional<BrokerUrl> parse_broker_url(std::string_view url);

}  // namespace minder::mqtt
