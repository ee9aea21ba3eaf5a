// Request routing: method + path pattern ("/api/v1/people/{id}/samples/{sid}") → handler, with
// the access level each route needs and the API's JSON error shape for everything that fails.
//
// Handlers are asynchronous: they get the request and a Reply to call exactly once, from any
// thread (the session posts the response back to its own strand). A handler that does heavy
// work (image decoding, detection, retraining) must hand it to another executor and reply from
// there: handlers are called on an I/O thread. Throwing ApiError (or calling reply with an error
// response) gives the client the documented error; any other exception becomes a 500.
//
// Thread-safety: routes are added before the server starts; dispatch() is const and may run on
// many threads at once. The access rules may be changed at any time (set_access).
#pragma once

#include <minder/api/access.hpp>
#include <minder/api/error.hpp>

#include <boost/beast/http/status.hpp>
#include <boost/beast/http/verb.hpp>
#include <nlohmann/json.hpp>

#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace minder::api {

namespace http = boost::beast::http;

struct Request {
  http::verb method = http::verb::get;
  std::string path;                            // decoded path, no query
  std::map<std::string, std::string> query;    // decoded query parameters
  std::map<std::string, std::string> params;   // path parameters by {name}
  std::string body;
  std::string content_type;                    // media type without parameters, lower case
  std::string content_type_full;               // the header as sent (multipart needs its boundary)
  std::optional<std::string> bearer;           // Authorization: Bearer … (or ?access_token= on streams)
  Caller caller;                               // what the bearer is (Router::identify)
  std::string client;                          // remote address
  std::size_t max_json_depth = 32;             // api.max_json_depth

  // The JSON body; throws ApiError 415 when the content type is not JSON, 400 when it does not
  // parse or nests deeper than max_json_depth.
  [[nodiscard]] nlohmann::json json_body() const;
};

struct Response {
  http::status status = http::status::ok;
  std::string body;
  std::string content_type = "application/json";
  std::vector<std::pair<std::string, std::string>> headers;

  [[nodiscard]] static Response json(const nlohmann::json& j, http::status s = http::status::ok);
  [[nodiscard]] static Response error(const ApiError& e);
};

using Reply = std::function<void(Response)>;
using Handler = std::function<void(Request, Reply)>;
using SyncHandler = std::function<Response(const Request&)>;

struct RouteInfo {
  http::verb method;
  std::string pattern;
  Access access;
};

class Router {
 public:
  void add(http::verb method, std::string pattern, Access access, Handler handler);
  // Convenience: a handler that answers at once on the I/O thread (cheap work only).
  void add_sync(http::verb method, std::string pattern, Access access, SyncHandler handler);
  // Called for GET/HEAD requests outside /api/ that match no route (static files).
  void set_fallback(Handler handler);

  void set_access(AccessRules rules);
  [[nodiscard]] Caller identify(const std::optional<std::string>& bearer) const;
  [[nodiscard]] bool permits(Access access, Role role) const;
  // The media types a route's request body may have (its OpenAPI requestBody); a route given none
  // takes no body. Throws std::invalid_argument when no such route was added.
  void accept_bodies(http::verb method, const std::string& pattern, std::vector<std::string> media_types);

  // Finds the route, checks the caller's access (request.caller: 401 without a token, 403 with
  // one that does not allow it), then the body's media type (415), then calls the handler; every
  // failure replies with the JSON error.
  void dispatch(Request request, Reply reply) const;
  // The route table, for the OpenAPI test, metrics and 405 answers.
  [[nodiscard]] std::vector<RouteInfo> routes() const;
  // The pattern a path matches ("/api/v1/people/{id}"), for metrics labels; "other" when none.
  [[nodiscard]] std::string route_label(http::verb method, const std::string& path) const;

 private:
  struct Route {
    http::verb method;
    std::string pattern;
    std::vector<std::string> segments;
    Access access;
    Handler handler;
    std::vector<std::string> accepts;  // media types of the body; empty = no body
  };
  [[nodiscard]] static bool match(const Route& r, const std::vector<std::string>& segs,
                                  std::map<std::string, std::string>* params);

  std::vector<Route> routes_;
  Handler fallback_;
  mutable std::mutex access_mutex_;
  AccessRules access_;
};

// Splits "/a/b/" into {"a","b"}.
[[nodiscard]] std::vector<std::string> split_path(const std::string& path);
// Percent-decoding; nullopt for malformed escapes or an encoded NUL.
[[nodiscard]] std::optional<std::string> percent_decode(std::string_view s, bool plus_is_space = false);

}  // namespace minder::api
