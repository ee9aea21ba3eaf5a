#include <minder/server/config/config_schema.hpp>
#include <minder/server/config/section_reader.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace minder::server {

using nlohmann::json;

namespace {

const json& object_schema_at(std::string_view path) {
  const json* s = &config_schema();
  while (!path.empty()) {
    const auto dot = path.find('.');
    const std::string key(path.substr(0, dot));
    const auto props = s->find("properties");
    if (props == s->end() || !props->contains(key)) throw ConfigError(std::string(path), "is not in the config schema");
    s = &(*props)[key];
    path = dot == std::string_view::npos ? std::string_view() : path.substr(dot + 1);
  }
  return *s;
}

const json& properties_of(const json& schema, const std::string& path) {
  const auto it = schema.find("properties");
  if (it == schema.end() || !it->is_object()) throw ConfigError(path, "has no properties in the config schema");
  return *it;
}

// Whether the schema's "type" admits `type` ("" = any); an integer is a number, as in JSON Schema.
bool allows(const json& prop, std::string_view type) {
  const auto it = prop.find("type");
  if (type.empty() || it == prop.end()) return true;
  const auto admits = [&](const json& t) { return t == type || (type == "number" && t == "integer"); };
  if (it->is_string()) return admits(*it);
  return std::any_of(it->begin(), it->end(), admits);
}

// "a, b" for the message; "" prints as "" so an empty choice stays visible.
std::string names_of(const json& values) {
  std::string list;
  for (const auto& v : values) list += (list.empty() ? "" : ", ") + (v == "" ? std::string("\"\"") : v.is_string() ? v.get<std::string>() : v.dump());
  return list;
}

}  // namespace

SectionReader::SectionReader(const json& value, std::string path, Nulls nulls)
    : SectionReader(value, path, object_schema_at(path), nulls) {}

SectionReader::SectionReader(const json& value, std::string path, const json& schema, Nulls nulls)
    : value_(value), path_(std::move(path)), properties_(properties_of(schema, path_)), nulls_(nulls) {
  if (!value_.is_object()) throw ConfigError(path_, "must be an object");
}

std::string SectionReader::dotted(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

void SectionReader::fail(std::string_view key, const std::string& why) const { throw ConfigError(dotted(key), why); }

bool SectionReader::has(const char* key) const {
  const auto it = value_.find(key);
  return it != value_.end() && !(nulls_ == Nulls::absent && it->is_null());
}

const json& SectionReader::property(const char* key, std::string_view type) {
  const auto it = properties_.find(key);
  if (it == properties_.end()) fail(key, "is read but not in the config schema");
  if (!allows(*it, type)) fail(key, "is read as " + std::string(type) + " but the config schema says " + it->at("type").dump());
  read_.emplace_back(key);
  return *it;
}

const json* SectionReader::value_of(const char* key, const json& prop) const {
  const auto it = value_.find(key);
  if (it != value_.end() && !(nulls_ == Nulls::absent && it->is_null())) return &*it;
  const auto d = prop.find("default");
  return d == prop.end() || d->is_null() ? nullptr : &*d;
}

const json* SectionReader::find(const char* key) {
  (void)property(key, "");  // any type
  const auto it = value_.find(key);
  if (it == value_.end() || (nulls_ == Nulls::absent && it->is_null())) return nullptr;
  return &*it;
}

void SectionReader::check_bounds(const char* key, const json& prop, const json& v) const {
  const double d = v.get<double>();
  const auto bound = [&](const char* name) -> const json* {
    const auto it = prop.find(name);
    return it == prop.end() ? nullptr : &*it;
  };
  if (const json* b = bound("exclusiveMinimum"); b && d <= b->get<double>())
    fail(key, "must be greater than " + b->dump() + ", got " + v.dump());
  if (const json* b = bound("minimum"); b && d < b->get<double>())
    fail(key, "must be at least " + b->dump() + ", got " + v.dump());
  if (const json* b = bound("exclusiveMaximum"); b && d >= b->get<double>())
    fail(key, "must be less than " + b->dump() + ", got " + v.dump());
  if (const json* b = bound("maximum"); b && d > b->get<double>())
    fail(key, "must be at most " + b->dump() + ", got " + v.dump());
  if (const auto e = prop.find("enum"); e != prop.end() && std::find(e->begin(), e->end(), v) == e->end())
    fail(key, "must be one of " + names_of(*e) + ", got " + v.dump());
}

void SectionReader::boolean(const char* key, bool& out) {
  if (const json* v = value_of(key, property(key, "boolean"))) {
    if (!v->is_boolean()) fail(key, "must be true or false, got " + v->dump());
    out = v->get<bool>();
  }
}

std::optional<double> SectionReader::number_at(const char* key) {
  const json& prop = property(key, "number");
  const json* v = value_of(key, prop);
  if (!v) return std::nullopt;
  if (!v->is_number()) fail(key, "must be a number, got " + v->dump());
  if (!std::isfinite(v->get<double>())) fail(key, "must be finite");
  check_bounds(key, prop, *v);
  return v->get<double>();
}

void SectionReader::number(const char* key, double& out) {
  if (const auto d = number_at(key)) out = *d;
}

void SectionReader::number(const char* key, float& out) {
  if (const auto d = number_at(key)) out = static_cast<float>(*d);
}

void SectionReader::optional_number(const char* key, std::optional<double>& out) {
  out.reset();
  if (const auto it = value_.find(key); it != value_.end() && it->is_null()) {
    (void)property(key, "null");
    return;
  }
  if (const auto d = number_at(key)) out = *d;
}

std::optional<long long> SectionReader::integer_at(const char* key) {
  const json& prop = property(key, "integer");
  const json* v = value_of(key, prop);
  if (!v) return std::nullopt;
  // A float with an integral value (3.0) is an integer in JSON Schema, but not in nlohmann's
  // is_number_integer(); the schema fragments say "integer", and 3.0 there is a slip worth naming.
  if (!v->is_number_integer()) fail(key, "must be an integer, got " + v->dump());
  check_bounds(key, prop, *v);
  // Unsigned values beyond long long would wrap in get<long long>().
  constexpr auto kMax = std::numeric_limits<long long>::max();
  if (v->is_number_unsigned() && v->get<unsigned long long>() > static_cast<unsigned long long>(kMax))
    fail(key, "must be at most " + std::to_string(kMax) + ", got " + v->dump());
  return v->get<long long>();
}

void SectionReader::millis(const char* key, std::chrono::milliseconds& out) {
  if (const auto v = integer_at(key)) out = std::chrono::milliseconds(*v);
}

void SectionReader::string(const char* key, std::string& out) {
  if (const json* v = value_of(key, property(key, "string"))) {
    if (!v->is_string()) fail(key, "must be a string, got " + v->dump());
    if (v->get_ref<const std::string&>().empty()) fail(key, "must not be empty");
    out = v->get<std::string>();
  }
}

void SectionReader::nullable_string(const char* key, std::string& out) {
  const json& prop = property(key, "string");
  out.clear();
  if (const json* v = value_of(key, prop); v && !v->is_null()) {
    if (!v->is_string()) fail(key, "must be a string or null, got " + v->dump());
    if (v->get_ref<const std::string&>().empty()) fail(key, "must not be empty (null = not configured)");
    out = v->get<std::string>();
  }
}

void SectionReader::strings(const char* key, std::vector<std::string>& out) {
  const json* v = value_of(key, property(key, "array"));
  if (!v) return;
  if (!v->is_array()) fail(key, "must be an array of strings, got " + v->dump());
  std::vector<std::string> items;
  for (std::size_t i = 0; i < v->size(); ++i) {
    const json& item = (*v)[i];
    const std::string at = std::string(key) + "[" + std::to_string(i) + "]";
    if (!item.is_string()) fail(at, "must be a string, got " + item.dump());
    if (item.get_ref<const std::string&>().empty()) fail(at, "must not be empty");
    items.push_back(item.get<std::string>());
  }
  out = std::move(items);
}

bool SectionReader::name_at(const char* key, std::string& name) {
  const json& prop = property(key, "string");
  const auto names = prop.find("enum");
  if (names == prop.end()) fail(key, "is read as a name but the config schema gives no enum");
  const json* v = value_of(key, prop);
  if (!v) return false;
  if (!v->is_string()) fail(key, "must be one of " + names_of(*names) + ", got " + v->dump());
  name = v->get<std::string>();
  if (std::find(names->begin(), names->end(), *v) == names->end()) fail_choice(key, name);
  return true;
}

void SectionReader::fail_choice(const char* key, const std::string& got) const {
  fail(key, "must be one of " + names_of(properties_.at(key).at("enum")) + ", got \"" + got + "\"");
}

void SectionReader::one_of(const char* key, std::string& out) { (void)name_at(key, out); }

void SectionReader::section(const char* key, const std::function<void(SectionReader&)>& read) {
  const json& prop = property(key, "object");
  static const json kEmpty = json::object();
  const auto it = value_.find(key);
  const bool absent = it == value_.end() || (nulls_ == Nulls::absent && it->is_null());
  if (absent && prop.contains("default") && prop["default"].is_null()) return;
  SectionReader child(absent ? kEmpty : *it, dotted(key), prop, nulls_);
  read(child);
  child.finish();
}

void SectionReader::finish() const {
  for (const auto& [key, v] : value_.items())
    if (std::find(read_.begin(), read_.end(), key) == read_.end()) fail(key, "unknown key");
  for (const auto& [key, v] : properties_.items())
    if (std::find(read_.begin(), read_.end(), key) == read_.end()) fail(key, "is in the config schema but no reader reads it");
}

}  // namespace minder::server
