#include <minder/api/error.hpp>

#include <nlohmann/json.hpp>

namespace minder::api {

std::string error_body(const std::string& code, const std::string& message,
                       const std::optional<std::string>& field) {
  nlohmann::json e = {{"code", code}, {"message", message}};
  if (field) e["field"] = *field;
  return nlohmann::json{{"error", e}}.dump();
}

}  // namespace minder::api
