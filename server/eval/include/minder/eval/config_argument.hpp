// The `--config JSON|FILE` argument of minder-eval's commands: a JSON object given inline (the
// text starts with '{') or the path of a file holding one (read like minderd's --config FILE).
// Throws UsageError with the reason when the text is not JSON, not an object, or the file
// cannot be read or parsed. An empty text is the empty object.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace minder::eval {

[[nodiscard]] nlohmann::json config_argument(const std::string& text);

}  // namespace minder::eval
