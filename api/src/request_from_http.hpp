// Internal: the request as the Router sees it, from the request Beast parsed — the decoded path
// and query, the media type, the bearer token. Pure; thread-safe.
#pragma once

#include <minder/api/router.hpp>

#include <boost/beast/http/message.hpp>
#include <boost/beast/http/string_body.hpp>

#include <optional>
#include <string>

namespace minder::api {

// nullopt when the target is malformed: a bad percent escape or an encoded NUL in the path or the
// query, or a path that does not start with '/'.
[[nodiscard]] std::optional<Request> to_request(
    const boost::beast::http::request<boost::beast::http::string_body>& req, std::string client);

}  // namespace minder::api
