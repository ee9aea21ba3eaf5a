#include <minder/api/host_check.hpp>

#include <algorithm>
#include <cctype>

namespace minder::api {

namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return std::tolower(c); });
  return out;
}

bool digits(std::string_view s) {
  return !s.empty() && s.size() <= 5 && std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c); });
}

// The address itself, or the IPv4 address inside an IPv4-mapped IPv6 one (a dual-stack bind).
boost::asio::ip::address unmapped(const boost::asio::ip::address& a) {
  if (a.is_v6() && a.to_v6().is_v4_mapped())
    return boost::asio::ip::make_address_v4(boost::asio::ip::v4_mapped, a.to_v6());
  return a;
}

}  // namespace

std::optional<std::string> host_name(std::string_view h) {
  std::string_view name;
  if (!h.empty() && h.front() == '[') {
    const auto close = h.find(']');
    if (close == std::string_view::npos) return std::nullopt;
    const auto rest = h.substr(close + 1);
    if (!rest.empty() && (rest.front() != ':' || !digits(rest.substr(1)))) return std::nullopt;
    name = h.substr(1, close - 1);
  } else {
    const auto colon = h.find(':');
    if (colon != std::string_view::npos && (h.find(':', colon + 1) != std::string_view::npos || !digits(h.substr(colon + 1))))
      return std::nullopt;
    name = h.substr(0, colon);
    if (!name.empty() && name.back() == '.') name.remove_suffix(1);
  }
  if (name.empty()) return std::nullopt;
  return lower(name);
}

bool host_allowed(std::string_view host_header, const boost::asio::ip::address& local,
                  const std::vector<std::string>& allowed_hosts) {
  const auto name = host_name(host_header);
  if (!name) return false;
  if (*name == "localhost") return true;
  boost::system::error_code ec;
  const auto address = boost::asio::ip::make_address(*name, ec);
  if (!ec && (address.is_loopback() || unmapped(address) == unmapped(local))) return true;
  return std::any_of(allowed_hosts.begin(), allowed_hosts.end(), [&](const std::string& a) {
    const auto allowed = host_name(a);
    return allowed && *allowed == *name;
  });
}

bool origin_allowed(std::string_view origin, const boost::asio::ip::address& local,
                    const std::vector<std::string>& allowed_hosts, const std::vector<std::string>& cors_origins) {
  if (std::find(cors_origins.begin(), cors_origins.end(), origin) != cors_origins.end()) return true;
  const auto scheme = origin.find("://");
  if (scheme == std::string_view::npos) return false;
  const std::string s = lower(origin.substr(0, scheme));
  if (s != "http" && s != "https") return false;
  return host_allowed(origin.substr(scheme + 3), local, allowed_hosts);
}

}  // namespace minder::api
