// The live configuration: one JSON document, validated against config_schema().
//
// At start the effective config is built from layers, later ones winning:
//   schema defaults < --config FILE < overrides persisted by PATCH (DATA_DIR/config.json)
//   < command-line flags.
// Every layer's result, and every patched config, is validated against the schema and read once
// into the typed Config (read_config), which typed() hands out; nobody parses a section again.
// At run time patch() applies an RFC 7386 merge patch on top of the effective config (null resets a
// key to its built-in default), validates and reads the result, persists the accumulated
// overrides atomically (write, fsync, rename) and then tells the listeners the typed change.
//
// Thread-safe: every member may be called from any thread. Listeners run on the patching thread,
// after the new config is in place, one at a time; they must be quick (post real work elsewhere).
#pragma once

#include <minder/server/config/config.hpp>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace minder::server {

// Reads a JSON config file; throws ConfigError saying what is wrong (unreadable, bad JSON with
// the byte offset, not an object).
[[nodiscard]] nlohmann::json load_config_file(const std::filesystem::path& path);

// Writes `text` to `path` so that a crash leaves either the old or the new file, never a mix.
// Throws std::system_error.
void write_file_atomically(const std::filesystem::path& path, const std::string& text);

class ConfigStore {
 public:
  struct PatchResult {
    nlohmann::json config;                    // the new effective config
    std::vector<std::string> changed;         // dotted keys whose value changed
    std::vector<std::string> restart_required;  // changed keys marked x-restart in the schema
  };
  // Called after every accepted patch that changed a key, with the typed values before and after.
  using Listener = std::function<void(const ConfigChange& change)>;

  // Throws ConfigError naming the key of the first invalid value in any layer.
  ConfigStore(const nlohmann::json& file_layer, const nlohmann::json& cli_layer,
              std::optional<std::filesystem::path> overrides_path);

  // The effective document (schema defaults filled in, tokens hashed).
  [[nodiscard]] nlohmann::json get() const;
  // The effective config, read; a snapshot that a later patch does not change.
  [[nodiscard]] std::shared_ptr<const Config> typed() const;
  // Throws ConfigError (nothing changes) when the patch is not an object or the result is invalid.
  PatchResult patch(const nlohmann::json& merge_patch);
  void on_change(Listener listener);

 private:
  mutable std::mutex mutex_;
  std::shared_ptr<const Config> effective_;
  nlohmann::json overrides_;
  std::optional<std::filesystem::path> overrides_path_;
  std::mutex listeners_mutex_;
  std::vector<Listener> listeners_;
};

}  // namespace minder::server
