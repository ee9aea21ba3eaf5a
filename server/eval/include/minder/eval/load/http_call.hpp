// One synchronous HTTP/1.1 request on a fresh connection to the server under load, with a
// deadline, for the load generator's REST and upload traffic. Thread-safe (no shared state).
#pragma once

#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/http/verb.hpp>

#include <chrono>
#include <string>

namespace minder::eval::load {

struct HttpAnswer {
  unsigned status = 0;
  std::string body;
};

// Throws boost::system::system_error on transport failures (refused, reset, timed out).
HttpAnswer http_call(const boost::asio::ip::tcp::endpoint& ep, boost::beast::http::verb verb, const std::string& target,
                     const std::string& body = {}, const std::string& content_type = {},
                     std::chrono::seconds timeout = std::chrono::seconds(10));

}  // namespace minder::eval::load
