#include <minder/server/config/config_store.hpp>
#include <minder/server/config/schema.hpp>
#include <minder/server/config_error.hpp>

#include <minder/api/access.hpp>

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <fstream>
#include <sstream>
#include <system_error>

namespace minder::server {
namespace {

using nlohmann::json;

json merged(json base, const json& patch) {
  base.merge_patch(patch);
  return base;
}

// The config keeps tokens only in their hashed form (api::hashed_token), in memory and in the
// overrides file. Applied after validation, so a plain token's own rules (its length) are
// checked on the text that was given.
json with_hashed_tokens(json config) {
  if (!config.contains("api") || !config["api"].is_object()) return config;
  for (const char* key : {"token", "read_token"})
    if (auto& t = config["api"][key]; t.is_string()) t = api::hashed_token(t.get<std::string>());
  return config;
}

// The document read (read_config), its tokens then hashed.
Config accepted(json document) {
  Config c = read_config(std::move(document));
  c.document = with_hashed_tokens(std::move(c.document));
  return c;
}

// A layer on top of `base`, accepted, so that an error names the layer it came from.
Config apply_layer(const Config& base, const json& layer, const std::string& layer_name) {
  if (layer.is_null()) return base;
  if (!layer.is_object()) throw ConfigError("", layer_name + " must be a JSON object");
  try {
    return accepted(merged(base.document, layer));
  } catch (const ConfigError& e) {
    throw ConfigError(e.key, std::string(e.what()).substr(e.key.empty() ? 0 : e.key.size() + 2) + " (in " + layer_name + ")");
  }
}

// RFC 6902 paths ("/api/token", "/sim/people/0/name") as dotted keys ("api.token", "sim.people").
std::vector<std::string> changed_keys(const json& before, const json& after) {
  std::vector<std::string> keys;
  for (const auto& op : json::diff(before, after)) {
    std::string path = op["path"].get<std::string>(), dotted;
    std::stringstream ss(path);
    std::string part;
    std::getline(ss, part, '/');  // leading empty segment
    while (std::getline(ss, part, '/')) {
      if (!part.empty() && part.find_first_not_of("0123456789") == std::string::npos) break;
      dotted += (dotted.empty() ? "" : ".") + part;
    }
    if (std::find(keys.begin(), keys.end(), dotted) == keys.end()) keys.push_back(dotted);
  }
  return keys;
}

// A merge patch may name a key only to delete it (null), which validation of the result would
// never see: check every key the patch names against the schema.
void check_patch_keys(const json& schema, const json& patch, const std::string& path) {
  for (const auto& [key, value] : patch.items()) {
    const std::string p = path.empty() ? key : path + "." + key;
    const json* child = nullptr;
    if (schema.contains("properties") && schema["properties"].contains(key)) child = &schema["properties"][key];
    else if (schema.contains("additionalProperties") && schema["additionalProperties"].is_object())
      child = &schema["additionalProperties"];
    if (!child) throw ConfigError(p, "unknown key");
    if (value.is_object()) check_patch_keys(*child, value, p);
  }
}

bool needs_restart(const std::string& dotted) {
  for (std::size_t end = dotted.find('.');; end = dotted.find('.', end + 1)) {
    const json* s = schema_at(config_schema(), dotted.substr(0, end));
    if (s && s->value("x-restart", false)) return true;
    if (end == std::string::npos) return false;
  }
}

void throw_errno(const std::string& what) { throw std::system_error(errno, std::generic_category(), what); }

}  // namespace

json load_config_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError("", "cannot read config file " + path.string());
  std::stringstream buf;
  buf << in.rdbuf();
  json j;
  try {
    j = json::parse(buf.str());
  } catch (const json::parse_error& e) {
    throw ConfigError("", "config file " + path.string() + " is not valid JSON (byte " +
                              std::to_string(e.byte) + ")");
  } catch (const json::out_of_range&) {
    // How nlohmann::json reports a number beyond a double's range (1e309).
    throw ConfigError("", "config file " + path.string() + " is not valid JSON (a number beyond a double's range)");
  }
  if (!j.is_object()) throw ConfigError("", "config file " + path.string() + " must hold a JSON object");
  return j;
}

void write_file_atomically(const std::filesystem::path& path, const std::string& text) {
  const std::string tmp = path.string() + ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);  // it may hold tokens
  if (fd < 0) throw_errno("open " + tmp);
  // A failed write leaves no half-written temporary behind (the old file is untouched).
  const auto fail = [&](const std::string& what) {
    const int err = errno;
    ::close(fd);
    ::unlink(tmp.c_str());
    errno = err;
    throw_errno(what + " " + tmp);
  };
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) fail("write");
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) fail("fsync");
  ::close(fd);
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    errno = err;
    throw_errno("rename " + tmp);
  }
  // The rename itself is durable only once the directory entry is on disk.
  const auto dir = path.parent_path().empty() ? std::filesystem::path(".") : path.parent_path();
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
}

ConfigStore::ConfigStore(const json& file_layer, const json& cli_layer,
                         std::optional<std::filesystem::path> overrides_path)
    : overrides_(json::object()), overrides_path_(std::move(overrides_path)) {
  Config config = apply_layer(accepted(json::object()), file_layer, "the config file");
  if (overrides_path_ && std::filesystem::exists(*overrides_path_)) {
    overrides_ = load_config_file(*overrides_path_);
    config = apply_layer(config, overrides_, overrides_path_->string());
    // A plain token in the overrides (written by hand) is replaced by its hash on disk as well.
    if (auto hashed = with_hashed_tokens(overrides_); hashed != overrides_) {
      write_file_atomically(*overrides_path_, hashed.dump(2) + "\n");
      overrides_ = std::move(hashed);
    }
  }
  effective_ = std::make_shared<const Config>(apply_layer(config, cli_layer, "the command line"));
}

json ConfigStore::get() const {
  std::lock_guard lock(mutex_);
  return effective_->document;
}

std::shared_ptr<const Config> ConfigStore::typed() const {
  std::lock_guard lock(mutex_);
  return effective_;
}

ConfigStore::PatchResult ConfigStore::patch(const json& merge_patch) {
  if (!merge_patch.is_object()) throw ConfigError("", "a config patch must be a JSON object");
  PatchResult result;
  std::shared_ptr<const Config> before, after;
  {
    std::lock_guard lock(mutex_);
    before = effective_;
    check_patch_keys(config_schema(), merge_patch, "");
    after = std::make_shared<const Config>(accepted(merged(effective_->document, merge_patch)));
    json overrides = with_hashed_tokens(merged(overrides_, merge_patch));
    if (overrides_path_) write_file_atomically(*overrides_path_, overrides.dump(2) + "\n");
    overrides_ = std::move(overrides);
    effective_ = after;
    result.config = after->document;
  }
  result.changed = changed_keys(before->document, result.config);
  for (const auto& key : result.changed)
    if (needs_restart(key)) result.restart_required.push_back(key);
  if (!result.changed.empty()) {
    const ConfigChange change{before, after};
    std::lock_guard lock(listeners_mutex_);
    for (const auto& l : listeners_) l(change);
  }
  return result;
}

void ConfigStore::on_change(Listener listener) {
  std::lock_guard lock(listeners_mutex_);
  listeners_.push_back(std::move(listener));
}

}  // namespace minder::server
