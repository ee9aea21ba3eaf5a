// Reads one JSON object of the config at its dotted path ("detector.haar") into typed values.
//
// Every getter takes a key, marks it as read and, when the key is present, checks its type and
// range (or its name against a closed set) before it writes the output; an absent key leaves the
// output as it was, so callers pre-load defaults. finish() then refuses the first key that no
// getter asked for ("detector.haar.scal_factor: unknown key"), so a typo never passes silently.
// Every failure is a ConfigError whose key is the full dotted path of the offending value and
// whose message reads like the schema validator's ("must be at most 2, got 3.5").
//
// JSON null is a type error unless the getter says otherwise (nullable_string, optional_number)
// or the reader was built with Nulls::absent, under which a null reads as if the key were absent
// (the devices section: "baud": null = the device's default).
//
// A reader borrows the JSON value: it must outlive the reader. Not thread-safe (plain state).
#pragma once

#include <minder/server/config_error.hpp>

#include <nlohmann/json.hpp>

#include <chrono>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace minder::server {

class SectionReader {
 public:
  enum class Nulls { invalid, absent };
  // Whether a number's lower bound itself is allowed (JSON Schema minimum / exclusiveMinimum).
  enum class Lower { inclusive, exclusive };
  static constexpr double kNoLimit = std::numeric_limits<double>::infinity();

  // Throws ConfigError(path, "must be an object") for anything but an object.
  SectionReader(const nlohmann::json& value, std::string path, Nulls nulls = Nulls::invalid);

  [[nodiscard]] const std::string& path() const { return path_; }
  [[nodiscard]] std::string dotted(std::string_view key) const;

  // The raw value at `key` (marked as read), or nullptr when absent (or null under Nulls::absent).
  [[nodiscard]] const nlohmann::json* find(const char* key);
  // Whether `key` is present (not null under Nulls::absent); does not mark it as read.
  [[nodiscard]] bool has(const char* key) const;

  void boolean(const char* key, bool& out);
  // A finite number in [lo, hi] ((lo, hi] with Lower::exclusive); hi = kNoLimit for none.
  void number(const char* key, double& out, double lo, double hi, Lower lower = Lower::inclusive);
  void number(const char* key, float& out, double lo, double hi, Lower lower = Lower::inclusive);
  // As number(); null resets `out`.
  void optional_number(const char* key, std::optional<double>& out, double lo, double hi,
                       Lower lower = Lower::inclusive);
  // An integer in [lo, hi].
  template <class Int>
  void integer(const char* key, Int& out, long long lo, long long hi) {
    if (const auto v = integer_at(key, lo, hi)) out = static_cast<Int>(*v);
  }
  // Whole milliseconds in [lo, hi].
  void millis(const char* key, std::chrono::milliseconds& out, long long lo, long long hi);
  // A non-empty string.
  void string(const char* key, std::string& out);
  // A non-empty string, or null for "not configured" (clears `out`).
  void nullable_string(const char* key, std::string& out);
  // A string out of `names`.
  void one_of(const char* key, std::string& out, const std::vector<std::string_view>& names);
  // A name that `parse` maps to a value (nullopt = unknown); `names` lists the accepted ones for
  // the message ("pf, camshift").
  template <class T, class Parse>
  void choice(const char* key, T& out, Parse parse, std::string_view names) {
    if (const std::string* s = name_at(key, names)) {
      const auto v = parse(*s);
      if (!v) fail_choice(key, *s, names);
      out = *v;
    }
  }
  // The nested object at `key`, if present, read by `read(SectionReader&)` and then finished.
  void section(const char* key, const std::function<void(SectionReader&)>& read);

  // Throws for the first key of the object that no getter (or find()) asked for.
  void finish() const;

  // Throws ConfigError(dotted(key), why): for the checks between keys that stay with the caller.
  [[noreturn]] void fail(std::string_view key, const std::string& why) const;

 private:
  std::optional<long long> integer_at(const char* key, long long lo, long long hi);
  std::optional<double> number_at(const char* key, double lo, double hi, Lower lower);
  const std::string* name_at(const char* key, std::string_view names);
  [[noreturn]] void fail_choice(const char* key, const std::string& got, std::string_view names) const;

  const nlohmann::json& value_;
  std::string path_;
  Nulls nulls_;
  std::vector<std::string> read_;
};

}  // namespace minder::server
