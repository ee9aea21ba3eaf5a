#include <minder/server/config/config_schema.hpp>
#include <minder/server/config_error.hpp>

#include <string_view>
#include <utility>
#include <vector>

namespace minder::server {
namespace detail {
const std::vector<std::pair<std::string_view, std::string_view>>& config_schema_fragments();
}

const nlohmann::json& config_schema() {
  // Parsed once; a fragment that is not valid JSON is a build defect, reported by key.
  static const nlohmann::json schema = [] {
    nlohmann::json props = nlohmann::json::object();
    for (const auto& [key, text] : detail::config_schema_fragments()) {
      try {
        props[std::string(key)] = nlohmann::json::parse(text);
      } catch (const nlohmann::json::parse_error& e) {
        throw ConfigError(std::string(key), std::string("schema fragment is not valid JSON: ") + e.what());
      }
    }
    return nlohmann::json{{"$schema", "http://json-schema.org/draft-07/schema#"},
                          {"title", "minderd configuration"},
                          {"type", "object"},
                          {"additionalProperties", false},
                          {"properties", std::move(props)}};
  }();
  return schema;
}

}  // namespace minder::server
