#include <minder/server/openapi.hpp>

#include <stdexcept>
#include <string_view>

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

}  // namespace minder::server
