#include <minder/mqtt/broker_url.hpp>

#include <charconv>

namespace minder::mqtt {

std::optional<BrokerUrl> parse_broker_url(std::string_view url) {
  BrokerUrl out;
  if (url.starts_with("mqtt://")) {
    url.remove_prefix(7);
  } else if (url.starts_with("mqtts://")) {
    url.remove_prefix(8);
    out.tls = true;
    out.port = 8883;
  } else {
    return std::nullopt;
  }
  std::string_view host = url, port;
  bool bracketed = false;
  if (url.starts_with('[')) {
    const auto close = url.find(']');
    if (close == std::string_view::npos) return std::nullopt;
    host = url.substr(1, close - 1);
    bracketed = true;
    const auto rest = url.substr(close + 1);
    if (!rest.empty()) {
      if (rest.front() != ':') return std::nullopt;
      port = rest.substr(1);
      if (port.empty()) return std::nullopt;
    }
  } else if (const auto colon = url.rfind(':'); colon != std::string_view::npos) {
    host = url.substr(0, colon);
    port = url.substr(colon + 1);
    if (port.empty()) return std::nullopt;
  }
  const std::string_view forbidden = bracketed ? "/@?#[] " : "/@?#:[] ";
  if (host.empty() || host.find_first_of(forbidden) != std::string_view::npos) return std::nullopt;
  if (!port.empty()) {
    int p = 0;
    const auto [end, ec] = std::from_chars(port.data(), port.data() + port.size(), p);
    if (ec != std::errc() || end != port.data() + port.size() || p < 1 || p > 65535) return std::nullopt;
    out.port = p;
  }
  out.host = std::string(host);
  return out;
}

}  // namespace minder::mqtt
