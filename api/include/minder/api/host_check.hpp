// The defence against DNS rebinding and cross-site requests: a request is answered only when its
// Host names this server, and a browser request only when its Origin is this server or a
// configured CORS origin.
//
// A page on evil.example whose name is made to resolve to this machine reaches the server with
// "Host: evil.example"; a page on evil.example calling http://127.0.0.1:8080 directly sends
// "Origin: http://evil.example". Allowed names: localhost, loopback addresses (127.0.0.0/8,
// ::1), the address the client connected to (the bind address, or for a wildcard bind the
// interface's address), and the names listed in api.allowed_hosts; any port, case-insensitive,
// a trailing dot ignored.
//
// Pure functions; thread-safe.
#pragma once

#include <boost/asio/ip/address.hpp>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace minder::api {

// The host part of a Host header value ("[::1]:8080" -> "::1", "Example.org." -> "example.org");
// nullopt when it is malformed.
[[nodiscard]] std::optional<std::string> host_name(std::string_view host_header);

// Whether `host_header` names this server, reached at `local` (the connection's local address).
[[nodiscard]] bool host_allowed(std::string_view host_header, const boost::asio::ip::address& local,
                                const std::vector<std::string>& allowed_hosts);

// Whether a request with this Origin header may be answered: an origin on an allowed host, or
// one listed in `cors_origins`. "null" (sandboxed frames, files) is refused.
[[nodiscard]] bool origin_allowed(std::string_view origin, const boost::asio::ip::address& local,
                                  const std::vector<std::string>& allowed_hosts,
                                  const std::vector<std::string>& cors_origins);

}  // namespace minder::api
