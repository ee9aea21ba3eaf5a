// The one JSON error shape of the API: {"error":{"code":"…","message":"…","field":"…"}}.
// Handlers throw ApiError for an expected failure of a request; the session turns it into the
// response with that status. Pure values; thread-safe.
#pragma once

#include <ostream>  // Beast's header-only status.hpp streams a string_view without including it

#include <boost/beast/http/status.hpp>

#include <optional>
#include <stdexcept>
#include <string>

namespace minder::api {

struct ApiError : std::runtime_error {
  ApiError(boost::beast::http::status s, std::string c, const std::string& message,
           std::optional<std::string> f = std::nullopt)
      : std::runtime_error(message), status(s), code(std::move(c)), field(std::move(f)) {}

  boost::beast::http::status status;
  std::string code;                  // stable, machine-readable: "bad_json", "not_found", ...
  std::optional<std::string> field;  // the offending field or key, when there is one
};

[[nodiscard]] std::string error_body(const std::string& code, const std::string& message,
                                     const std::optional<std::string>& field = std::nullopt);

}  // namespace minder::api
