#include <minder/api/error.hpp>

#include <nlohmann/json.hpp>

namespace minder::api {

std::string error_body(const std::string& code, const std::string& message,
                       const std::optional<std::string>& field) {
  nlohmann::json e = {{"code", code}, {"message", message}};
  if (field) e["field"] = *field;
  // The message may quote the client's own bytes (a percent-decoded path), which need not be
  // UTF-8: those are replaced by U+FFFD rather than failing the answer.
  return nlohmann::json{{"error", e}}.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace minder::api
