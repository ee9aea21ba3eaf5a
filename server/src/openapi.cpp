#include <minder/server/openapi.hpp>

#include <cctype>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace minder::server {
namespace detail {
std::string_view openapi_text();
}

const nlohmann::json& openapi_document() {
  static const nlohmann::json doc = [] {
    nlohmann::json d;
    try {
      d = nlohmann::json::parse(detail::openapi_text());
    } catch (const nlohmann::json::parse_error& e) {
      throw std::runtime_error(std::string("server/openapi/openapi.json is not valid JSON: ") + e.what());
    }
    d["info"]["version"] = MINDER_VERSION;
    return d;
  }();
  return doc;
}

void accept_documented_bodies(api::Router& router) {
  for (const auto& [path, item] : openapi_document()["paths"].items())
    for (const auto& [method, op] : item.items()) {
      if (!op.is_object() || !op.contains("requestBody")) continue;
      std::vector<std::string> types;
      for (const auto& [type, media] : op["requestBody"]["content"].items()) types.push_back(type);
      std::string verb = method;
      for (auto& ch : verb) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
      router.accept_bodies(boost::beast::http::string_to_verb(verb), path, std::move(types));
    }
}

}  // namespace minder::server
