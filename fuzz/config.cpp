// Config loading, validation and merge patches: the input up to its first NUL is a config file,
// the rest a PATCH body. The file goes through load_config_file (from disk, as at start-up) into
// a ConfigStore; the patch through ConfigStore::patch, as PATCH /api/v1/config applies it. Bad
// input may only ever be a ConfigError (naming its key); a store that accepted a file or a patch
// holds a config that validates against the schema.
#include "fuzz_support.hpp"

#include <minder/server/config/config_store.hpp>
#include <minder/server/config/schema.hpp>
#include <minder/server/config_error.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <unistd.h>

using minder::fuzz::require;
using minder::server::ConfigError;
using minder::server::ConfigStore;
using nlohmann::json;

namespace {

const std::filesystem::path& scratch_file() {
  static const std::filesystem::path file = [] {
    const char* tmp = std::getenv("TMPDIR");
    return std::filesystem::path(tmp ? tmp : "/tmp") / ("minder-fuzz-config-" + std::to_string(::getpid()) + ".json");
  }();
  return file;
}

std::optional<json> parse(std::string_view text) {
  try {
    return json::parse(text);
  } catch (const json::parse_error&) {
    return std::nullopt;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto [file_text, patch_text] = minder::fuzz::split_at_nul(minder::fuzz::as_text({data, size}));
  json file_layer = json::object();
  {
    std::ofstream(scratch_file(), std::ios::binary | std::ios::trunc).write(file_text.data(),
                                                                            static_cast<std::streamsize>(file_text.size()));
    try {
      file_layer = minder::server::load_config_file(scratch_file());
    } catch (const ConfigError&) {
      // Unreadable, not JSON or not an object: start-up stops naming the file; go on with none.
    }
  }
  std::optional<ConfigStore> store;
  try {
    store.emplace(file_layer, json(nullptr), std::nullopt);
  } catch (const ConfigError&) {
    store.emplace(json::object(), json(nullptr), std::nullopt);
  }
  const auto& schema = minder::server::config_schema();
  minder::server::validate(schema, store->get());  // throws (a crash here) if a bad config got in

  const auto patch = parse(patch_text);
  if (!patch) return 0;  // the API answers 400 bad_json
  const json before = store->get();
  try {
    const auto result = store->patch(*patch);
    minder::server::validate(schema, result.config);
    require(result.config == store->get(), "the patch result is the effective config");
  } catch (const ConfigError&) {
    require(store->get() == before, "a refused patch changes nothing");
  }
  return 0;
}
