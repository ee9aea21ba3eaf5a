// Start-up and config failures. `key` is the dotted path of the offending config key
// ("detector.method"); the message says why. main() prints it on one line and exits 2.
#pragma once

#include <stdexcept>
#include <string>

namespace minder::server {

struct ConfigError : std::runtime_error {
  ConfigError(std::string k, const std::string& why)
      : std::runtime_error(k.empty() ? why : k + ": " + why), key(std::move(k)) {}
  std::string key;
};

}  // namespace minder::server
