#include <minder/eval/config_argument.hpp>

#include <minder/eval/command.hpp>

#include <minder/server/config/config_store.hpp>

namespace minder::eval {

nlohmann::json config_argument(const std::string& text) {
  if (text.empty()) return nlohmann::json::object();
  nlohmann::json user;
  if (text.front() == '{') {
    user = nlohmann::json::parse(text, nullptr, false);
    if (user.is_discarded()) throw UsageError("--config: not valid JSON");
  } else {
    try {
      user = minder::server::load_config_file(text);
    } catch (const std::exception& e) {
      throw UsageError(std::string("--config: ") + e.what());
    }
  }
  if (!user.is_object()) throw UsageError("--config: not a JSON object");
  return user;
}

}  // namespace minder::eval
