// Helpers for tests that hold the API to its OpenAPI document: the documented operations, their
// statuses, $ref resolution, and a shallow check of a JSON body against a documented schema
// (type and required keys, following $ref and allOf).
#pragma once

#include <minder/server/openapi.hpp>

#include <nlohmann/json.hpp>

#include <set>
#include <string>

namespace minder::test {

// "GET /api/v1/people/{id}" for every documented operation.
inline std::set<std::string> documented_operations(const nlohmann::json& doc, bool include_websocket) {
  std::set<std::string> out;
  for (const auto& [path, item] : doc["paths"].items())
    for (const auto& [method, op] : item.items()) {
      if (method == "parameters") continue;
      if (!include_websocket && op.value("x-websocket", false)) continue;
      std::string m = method;
      for (auto& c : m) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
      out.insert(m + " " + path);
    }
  return out;
}

inline const nlohmann::json& operation(const nlohmann::json& doc, const std::string& key) {
  const auto space = key.find(' ');
  std::string method = key.substr(0, space);
  for (auto& c : method) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return doc["paths"][key.substr(space + 1)][method];
}

// Resolves a local "#/a/b" reference.
inline const nlohmann::json& resolve(const nlohmann::json& doc, const nlohmann::json& node) {
  if (!node.is_object() || !node.contains("$ref")) return node;
  const std::string ref = node["$ref"];
  return resolve(doc, doc.at(nlohmann::json::json_pointer(ref.substr(1))));
}

// Empty when `body` fits `schema` shallowly; otherwise what does not.
inline std::string shallow_mismatch(const nlohmann::json& doc, const nlohmann::json& schema_node, const nlohmann::json& body) {
  const auto& schema = resolve(doc, schema_node);
  if (schema.contains("allOf")) {
    for (const auto& part : schema["allOf"])
      if (auto why = shallow_mismatch(doc, part, body); !why.empty() && !(body.is_null() && schema.value("nullable", false)))
        return why;
    return "";
  }
  if (body.is_null() && schema.value("nullable", false)) return "";
  const std::string type = schema.value("type", "");
  if (type == "object" && !body.is_object()) return "expected an object, got " + body.dump().substr(0, 80);
  if (type == "array" && !body.is_array()) return "expected an array";
  if (type == "string" && !body.is_string()) return "expected a string";
  if (type == "integer" && !body.is_number_integer()) return "expected an integer";
  if (type == "number" && !body.is_number()) return "expected a number";
  if (type == "boolean" && !body.is_boolean()) return "expected a boolean";
  if (type == "object")
    for (const auto& key : schema.value("required", nlohmann::json::array()))
      if (!body.contains(key.get<std::string>())) return "missing required key " + key.get<std::string>();
  return "";
}

}  // namespace minder::test
