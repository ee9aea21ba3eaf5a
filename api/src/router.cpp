#include <minder/api/router.hpp>

#include <algorithm>
#include <exception>
#include <stdexcept>

namespace minder::api {

std::vector<std::string> split_path(const std::string& path) {
  std::vector<std::string> out;
  std::size_t pos = 0;
  while (pos < path.size()) {
    const auto slash = path.find('/', pos);
    const auto end = slash == std::string::npos ? path.size() : slash;
    if (end > pos) out.push_back(path.substr(pos, end - pos));
    pos = end + 1;
  }
  return out;
}

std::optional<std::string> percent_decode(std::string_view s, bool plus_is_space) {
  std::string out;
  out.reserve(s.size());
  auto hex = [](char c) -> int {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
  };
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '%') {
      if (i + 2 >= s.size()) return std::nullopt;
      const int hi = hex(s[i + 1]), lo = hex(s[i + 2]);
      if (hi < 0 || lo < 0) return std::nullopt;
      const char c = static_cast<char>(hi * 16 + lo);
      if (c == '\0') return std::nullopt;
      out.push_back(c);
      i += 2;
    } else if (plus_is_space && s[i] == '+') {
      out.push_back(' ');
    } else {
      out.push_back(s[i]);
    }
  }
  return out;
}

nlohmann::json Request::json_body() const {
  const std::size_t max_depth = max_json_depth;
  if (content_type != "application/json")
    throw ApiError(http::status::unsupported_media_type, "unsupported_media_type",
                   "expected Content-Type: application/json");
  // Depth is checked while parsing, so a deeply nested body never builds a deep tree.
  std::size_t depth = 0;
  bool too_deep = false;
  nlohmann::json::parser_callback_t limit = [&](int d, nlohmann::json::parse_event_t ev, nlohmann::json&) {
    if (ev == nlohmann::json::parse_event_t::object_start || ev == nlohmann::json::parse_event_t::array_start) {
      depth = static_cast<std::size_t>(d) + 1;
      if (depth > max_depth) too_deep = true;
    }
    return !too_deep;
  };
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(body, limit);
  } catch (const nlohmann::json::parse_error& e) {
    throw ApiError(http::status::bad_request, "bad_json",
                   "request body is not valid JSON (byte " + std::to_string(e.byte) + ")");
  } catch (const nlohmann::json::out_of_range&) {
    // How nlohmann::json reports a number beyond a double's range (1e309).
    throw ApiError(http::status::bad_request, "bad_json", "request body holds a number beyond a double's range");
  }
  if (too_deep)
    throw ApiError(http::status::bad_request, "bad_json",
                   "JSON nesting deeper than " + std::to_string(max_depth) + " levels");
  return j;
}

Response Response::json(const nlohmann::json& j, http::status s) {
  Response r;
  r.status = s;
  // Path parameters are the client's bytes and need not be UTF-8; see error_body.
  r.body = j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  return r;
}

Response Response::error(const ApiError& e) {
  Response r;
  r.status = e.status;
  r.body = error_body(e.code, e.what(), e.field);
  return r;
}

void Router::add(http::verb method, std::string pattern, Access access, Handler handler) {
  Route r{method, pattern, split_path(pattern), access, std::move(handler), {}};
  routes_.push_back(std::move(r));
}

void Router::add_sync(http::verb method, std::string pattern, Access access, SyncHandler handler) {
  add(method, std::move(pattern), access,
      [h = std::move(handler)](Request req, Reply reply) { reply(h(req)); });
}

void Router::set_fallback(Handler handler) { fallback_ = std::move(handler); }

void Router::set_access(AccessRules rules) {
  std::lock_guard lock(access_mutex_);
  access_ = std::move(rules);
}

Caller Router::identify(const std::optional<std::string>& bearer) const {
  std::lock_guard lock(access_mutex_);
  return access_.identify(bearer);
}

bool Router::permits(Access access, Role role) const {
  std::lock_guard lock(access_mutex_);
  return access_.permits(access, role);
}

void Router::accept_bodies(http::verb method, const std::string& pattern, std::vector<std::string> media_types) {
  for (auto& r : routes_)
    if (r.method == method && r.pattern == pattern) {
      r.accepts = std::move(media_types);
      return;
    }
  throw std::invalid_argument("no route " + std::string(http::to_string(method)) + " " + pattern);
}

bool Router::match(const Route& r, const std::vector<std::string>& segs, std::map<std::string, std::string>* params) {
  if (r.segments.size() != segs.size()) return false;
  for (std::size_t i = 0; i < segs.size(); ++i) {
    const std::string& p = r.segments[i];
    if (p.size() > 2 && p.front() == '{' && p.back() == '}') {
      if (params) (*params)[p.substr(1, p.size() - 2)] = segs[i];
    } else if (p != segs[i]) {
      return false;
    }
  }
  return true;
}

void Router::dispatch(Request request, Reply reply) const {
  const auto segs = split_path(request.path);
  const Route* found = nullptr;
  std::vector<std::string> allowed;
  for (const auto& r : routes_) {
    if (!match(r, segs, nullptr)) continue;
    if (r.method == request.method || (request.method == http::verb::head && r.method == http::verb::get)) {
      found = &r;
      break;
    }
    allowed.emplace_back(http::to_string(r.method));
  }
  try {
    if (!found) {
      const bool api_path = request.path.rfind("/api/", 0) == 0 || request.path == "/api";
      if (allowed.empty() && !api_path && fallback_ &&
          (request.method == http::verb::get || request.method == http::verb::head)) {
        fallback_(std::move(request), std::move(reply));
        return;
      }
      if (!allowed.empty()) {
        std::string allow;
        for (const auto& a : allowed) allow += (allow.empty() ? "" : ", ") + a;
        Response r = Response::error(ApiError(http::status::method_not_allowed, "method_not_allowed",
                                              "method not allowed on " + request.path + "; allowed: " + allow));
        r.headers.emplace_back("Allow", allow);
        reply(std::move(r));
        return;
      }
      throw ApiError(http::status::not_found, "not_found", "no such resource: " + request.path);
    }
    if (!permits(found->access, request.caller.role)) {
      if (request.caller.role == Role::none)
        throw ApiError(http::status::unauthorized, "unauthorized", "this request needs Authorization: Bearer TOKEN");
      throw ApiError(http::status::forbidden, "forbidden",
                     request.caller.role == Role::read ? "the read token may not make changes"
                                                       : "the token does not allow this request");
    }
    // A body only in a media type the operation takes, so a cross-site form (text/plain,
    // multipart) cannot reach an operation that reads JSON.
    if (!request.body.empty() &&
        std::find(found->accepts.begin(), found->accepts.end(), request.content_type) == found->accepts.end()) {
      std::string expected;
      for (const auto& a : found->accepts) expected += (expected.empty() ? "" : ", ") + a;
      throw ApiError(http::status::unsupported_media_type, "unsupported_media_type",
                     found->accepts.empty() ? request.path + " takes no request body"
                                            : "expected Content-Type: " + expected);
    }
    (void)match(*found, segs, &request.params);  // matched above; this pass fills the parameters
    found->handler(std::move(request), reply);
  } catch (const ApiError& e) {
    reply(Response::error(e));
  } catch (const std::exception& e) {
    reply(Response::error(ApiError(http::status::internal_server_error, "internal", e.what())));
  }
}

std::vector<RouteInfo> Router::routes() const {
  std::vector<RouteInfo> out;
  for (const auto& r : routes_) out.push_back({r.method, r.pattern, r.access});
  return out;
}

std::string Router::route_label(http::verb method, const std::string& path) const {
  const auto segs = split_path(path);
  for (const auto& r : routes_)
    if (r.method == method && match(r, segs, nullptr)) return r.pattern;
  return "other";
}

}  // namespace minder::api
