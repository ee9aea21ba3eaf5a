// Reads one JSON object of the config at its dotted path ("detector.haar") into typed values,
// with the config schema (config_schema.hpp) as the one description of its keys.
//
// A getter names only the key and the destination. It takes the key's type, bounds (minimum,
// maximum, exclusiveMinimum, exclusiveMaximum), enum and default from the key's schema property:
// a present value is checked against them before it is written; an absent key gets the schema
// default, so what a reader produces never depends on the destination's C++ initialiser. A
// default of null leaves a plain destination as it was (the devices' "baud": null = the device's
// own rate) and clears a nullable one (nullable_string, optional_number).
//
// The reader and the schema must agree, and a disagreement is a ConfigError at the first read:
// a getter for a key the schema lacks, or whose schema type is not the getter's ("the reader
// reads an integer"), and — from finish() — a schema property that no getter asked for. finish()
// also refuses the first key of the value that no getter asked for ("detector.haar.scal_factor:
// unknown key"), so a typo never passes silently. Every failure is a ConfigError whose key is
// the full dotted path and whose message reads like the schema validator's ("must be at most 2,
// got 3.5").
//
// JSON null is a type error unless the getter says otherwise (nullable_string, optional_number)
// or the reader was built with Nulls::absent, under which a null reads as if the key were absent.
//
// A reader borrows the JSON value and the schema: both must outlive it. Not thread-safe (plain
// state).
#pragma once

#include <minder/server/config_error.hpp>

#include <nlohmann/json.hpp>

#include <chrono>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace minder::server {

class SectionReader {
 public:
  enum class Nulls { invalid, absent };

  // The section of config_schema() at the dotted `path` ("control", "devices"; "" = the whole
  // document, whose keys are then named without a leading dot: "log_level"). Throws
  // ConfigError(path, "must be an object") for anything but an object, and ConfigError(path, …)
  // when the schema has no object at `path`.
  SectionReader(const nlohmann::json& value, std::string path, Nulls nulls = Nulls::invalid);
  // As above, with `schema` (an object schema with "properties") describing the value.
  SectionReader(const nlohmann::json& value, std::string path, const nlohmann::json& schema,
                Nulls nulls = Nulls::invalid);

  [[nodiscard]] const std::string& path() const { return path_; }
  [[nodiscard]] std::string dotted(std::string_view key) const;

  // The raw value at `key` (marked as read; no default, no checks), or nullptr when absent (or
  // null under Nulls::absent).
  [[nodiscard]] const nlohmann::json* find(const char* key);
  // Whether `key` is present (not null under Nulls::absent); does not mark it as read.
  [[nodiscard]] bool has(const char* key) const;

  void boolean(const char* key, bool& out);
  // A finite number within the schema's bounds.
  void number(const char* key, double& out);
  void number(const char* key, float& out);
  // As number(); null resets `out`.
  void optional_number(const char* key, std::optional<double>& out);
  // An integer within the schema's bounds (and out of its enum, if it has one).
  template <class Int>
  void integer(const char* key, Int& out) {
    if (const auto v = integer_at(key)) out = static_cast<Int>(*v);
  }
  // Whole milliseconds within the schema's bounds.
  void millis(const char* key, std::chrono::milliseconds& out);
  // A non-empty string.
  void string(const char* key, std::string& out);
  // A non-empty string, or null for "not configured" (clears `out`).
  void nullable_string(const char* key, std::string& out);
  // A string out of the schema's enum.
  void one_of(const char* key, std::string& out);
  // An array of non-empty strings (the items' patterns are the schema validator's to check).
  void strings(const char* key, std::vector<std::string>& out);
  // A name out of the schema's enum that `parse` maps to a value (nullopt = a name the schema
  // allows but the code does not know: a defect, reported like an unknown name).
  template <class T, class Parse>
  void choice(const char* key, T& out, Parse parse) {
    std::string name;
    if (!name_at(key, name)) return;
    const auto v = parse(name);
    if (!v) fail_choice(key, name);
    out = *v;
  }
  // The nested object at `key` read by `read(SectionReader&)` and then finished; an absent key
  // reads as {} (every nested default), unless its default is null (an optional part, such as a
  // device: then `read` is not called).
  void section(const char* key, const std::function<void(SectionReader&)>& read);

  // Throws for the first key of the object that no getter (or find()) asked for, then for the
  // first schema property that none asked for.
  void finish() const;

  // Throws ConfigError(dotted(key), why): for the checks between keys that stay with the caller.
  [[noreturn]] void fail(std::string_view key, const std::string& why) const;

 private:
  // The schema property of `key`, checked to allow JSON type `type`; marks `key` as read.
  const nlohmann::json& property(const char* key, std::string_view type);
  // The given value of `key`, else its schema default; nullptr when that is null.
  const nlohmann::json* value_of(const char* key, const nlohmann::json& prop) const;
  std::optional<long long> integer_at(const char* key);
  std::optional<double> number_at(const char* key);
  bool name_at(const char* key, std::string& name);
  void check_bounds(const char* key, const nlohmann::json& prop, const nlohmann::json& v) const;
  [[noreturn]] void fail_choice(const char* key, const std::string& got) const;

  const nlohmann::json& value_;
  std::string path_;
  const nlohmann::json& properties_;
  Nulls nulls_;
  std::vector<std::string> read_;
};

}  // namespace minder::server
