#include "request_from_http.hpp"

#include <algorithm>
#include <cctype>

namespace minder::api {

namespace beast = boost::beast;

namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

}  // namespace

std::optional<Request> to_request(const beast::http::request<beast::http::string_body>& req, std::string client) {
  Request r;
  r.method = req.method();
  const std::string target(req.target());
  const auto q = target.find('?');
  auto path = percent_decode(std::string_view(target).substr(0, q));
  if (!path || path->empty() || path->front() != '/') return std::nullopt;
  r.path = std::move(*path);
  if (q != std::string::npos) {
    const std::string qs = target.substr(q + 1);
    std::size_t pos = 0;
    while (pos < qs.size()) {
      const auto amp = qs.find('&', pos);
      const std::string kv = qs.substr(pos, amp == std::string::npos ? std::string::npos : amp - pos);
      const auto eq = kv.find('=');
      auto k = percent_decode(kv.substr(0, eq), true);
      auto v = percent_decode(eq == std::string::npos ? "" : kv.substr(eq + 1), true);
      if (!k || !v) return std::nullopt;
      if (!k->empty()) r.query[*k] = *v;
      if (amp == std::string::npos) break;
      pos = amp + 1;
    }
  }
  r.content_type_full = std::string(req[beast::http::field::content_type]);
  r.content_type = lower(r.content_type_full.substr(0, r.content_type_full.find(';')));
  while (!r.content_type.empty() && r.content_type.back() == ' ') r.content_type.pop_back();
  const std::string auth(req[beast::http::field::authorization]);
  if (auth.size() > 7 && lower(auth.substr(0, 7)) == "bearer ") r.bearer = auth.substr(7);
  r.body = req.body();
  r.client = std::move(client);
  return r;
}

}  // namespace minder::api
