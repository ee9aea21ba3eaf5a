#include <minder/server/config/schema.hpp>
#include <minder/server/config_error.hpp>

#include <cmath>
#include <regex>

namespace minder::server {
namespace {

using nlohmann::json;

bool has_type(const json& v, const std::string& t) {
  if (t == "object") return v.is_object();
  if (t == "array") return v.is_array();
  if (t == "string") return v.is_string();
  if (t == "boolean") return v.is_boolean();
  if (t == "null") return v.is_null();
  if (t == "number") return v.is_number();
  // JSON has one number type: 3.0 is as much an integer as 3.
  if (t == "integer") return v.is_number_integer() || (v.is_number_float() && std::floor(v.get<double>()) == v.get<double>());
  return false;
}

std::string type_list(const json& t) {
  if (t.is_string()) return t.get<std::string>();
  std::string out;
  for (const auto& x : t) out += (out.empty() ? "" : " or ") + x.get<std::string>();
  return out;
}

std::string kind_of(const json& v) {
  switch (v.type()) {
    case json::value_t::object: return "an object";
    case json::value_t::array: return "an array";
    case json::value_t::string: return "a string";
    case json::value_t::boolean: return "a boolean";
    case json::value_t::null: return "null";
    default: return "a number";
  }
}

std::string join(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }

void check_type(const json& schema, const json& v, const std::string& path) {
  if (!schema.contains("type")) return;
  const json& t = schema["type"];
  bool ok = false;
  if (t.is_string()) ok = has_type(v, t.get<std::string>());
  else for (const auto& x : t) ok = ok || has_type(v, x.get<std::string>());
  if (!ok) throw ConfigError(path, "expected " + type_list(t) + ", got " + kind_of(v));
}

void check_number(const json& s, const json& v, const std::string& path) {
  const double d = v.get<double>();
  if (s.contains("minimum") && d < s["minimum"].get<double>())
    throw ConfigError(path, "must be at least " + s["minimum"].dump() + ", got " + v.dump());
  if (s.contains("maximum") && d > s["maximum"].get<double>())
    throw ConfigError(path, "must be at most " + s["maximum"].dump() + ", got " + v.dump());
  if (s.contains("exclusiveMinimum") && d <= s["exclusiveMinimum"].get<double>())
    throw ConfigError(path, "must be greater than " + s["exclusiveMinimum"].dump() + ", got " + v.dump());
  if (s.contains("exclusiveMaximum") && d >= s["exclusiveMaximum"].get<double>())
    throw ConfigError(path, "must be less than " + s["exclusiveMaximum"].dump() + ", got " + v.dump());
}

void check_string(const json& s, const json& v, const std::string& path) {
  const auto& str = v.get_ref<const std::string&>();
  if (s.contains("minLength") && str.size() < s["minLength"].get<std::size_t>())
    throw ConfigError(path, "must be at least " + s["minLength"].dump() + " characters");
  if (s.contains("maxLength") && str.size() > s["maxLength"].get<std::size_t>())
    throw ConfigError(path, "must be at most " + s["maxLength"].dump() + " characters");
  if (!s.contains("pattern")) return;
  // std::regex matches by recursion, about one level per character: a long enough text would
  // overflow the stack before it matched, so a patterned value beyond this is refused outright.
  constexpr std::size_t kMaxPatternedLength = 4096;
  if (str.size() > kMaxPatternedLength)
    throw ConfigError(path, "must be at most " + std::to_string(kMaxPatternedLength) + " characters");
  if (!std::regex_search(str, std::regex(s["pattern"].get<std::string>())))
    throw ConfigError(path, "must match " + s["pattern"].dump() + ", got " + v.dump());
}

void check_object(const json& s, const json& v, const std::string& path) {
  if (s.contains("required"))
    for (const auto& r : s["required"])
      if (!v.contains(r.get<std::string>())) throw ConfigError(join(path, r.get<std::string>()), "is required");
  const json* props = s.contains("properties") ? &s["properties"] : nullptr;
  for (const auto& [key, child] : v.items()) {
    const std::string p = join(path, key);
    if (props && props->contains(key)) {
      validate((*props)[key], child, p);
    } else if (s.contains("additionalProperties") && s["additionalProperties"].is_object()) {
      validate(s["additionalProperties"], child, p);
    } else if (s.value("additionalProperties", json(false)) != json(true)) {
      throw ConfigError(p, "unknown key");
    }
  }
}

void check_array(const json& s, const json& v, const std::string& path) {
  if (s.contains("minItems") && v.size() < s["minItems"].get<std::size_t>())
    throw ConfigError(path, "needs at least " + s["minItems"].dump() + " items");
  if (s.contains("maxItems") && v.size() > s["maxItems"].get<std::size_t>())
    throw ConfigError(path, "takes at most " + s["maxItems"].dump() + " items");
  if (s.contains("items"))
    for (std::size_t i = 0; i < v.size(); ++i) validate(s["items"], v[i], path + "[" + std::to_string(i) + "]");
}

}  // namespace

void validate(const json& schema, const json& value, const std::string& path) {
  check_type(schema, value, path);
  if (schema.contains("enum")) {
    bool found = false;
    for (const auto& e : schema["enum"]) found = found || e == value;
    if (!found) throw ConfigError(path, "must be one of " + schema["enum"].dump() + ", got " + value.dump());
  }
  if (value.is_number()) check_number(schema, value, path);
  else if (value.is_string()) check_string(schema, value, path);
  else if (value.is_object()) check_object(schema, value, path);
  else if (value.is_array()) check_array(schema, value, path);
}

json with_defaults(const json& schema, json value) {
  if (value.is_null() && schema.contains("default")) value = schema["default"];
  const bool object_schema = schema.contains("properties");
  if (value.is_null() && object_schema && !schema.contains("default")) value = json::object();
  if (value.is_object() && object_schema) {
    for (const auto& [key, child] : schema["properties"].items()) {
      const bool missing = !value.contains(key);
      if (missing && !child.contains("default") && !child.contains("properties")) continue;
      json filled = with_defaults(child, missing ? json() : value[key]);
      if (missing && filled.is_null() && !child.contains("default")) continue;
      value[key] = std::move(filled);
    }
  }
  if (value.is_array() && schema.contains("items") && schema["items"].contains("properties"))
    for (auto& item : value) item = with_defaults(schema["items"], std::move(item));
  return value;
}

const json* schema_at(const json& schema, const std::string& dotted) {
  const json* s = &schema;
  std::size_t pos = 0;
  while (pos < dotted.size()) {
    const auto dot = dotted.find('.', pos);
    const std::string key = dotted.substr(pos, dot == std::string::npos ? std::string::npos : dot - pos);
    if (!s->contains("properties") || !(*s)["properties"].contains(key)) return nullptr;
    s = &(*s)["properties"][key];
    if (dot == std::string::npos) break;
    pos = dot + 1;
  }
  return s;
}

}  // namespace minder::server
