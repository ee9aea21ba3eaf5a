#include <minder/server/config/section_reader.hpp>

#include <algorithm>
#include <cmath>

namespace minder::server {

using nlohmann::json;

namespace {

// Bounds print as the schema writes them (1.01, not 1.010000), so both validators read alike.
std::string bound(double x) { return std::floor(x) == x && std::abs(x) < 1e15 ? std::to_string(static_cast<long long>(x)) : json(x).dump(); }

}  // namespace

SectionReader::SectionReader(const json& value, std::string path, Nulls nulls)
    : value_(value), path_(std::move(path)), nulls_(nulls) {
  if (!value_.is_object()) throw ConfigError(path_, "must be an object");
}

std::string SectionReader::dotted(std::string_view key) const { return path_ + "." + std::string(key); }

void SectionReader::fail(std::string_view key, const std::string& why) const { throw ConfigError(dotted(key), why); }

bool SectionReader::has(const char* key) const {
  const auto it = value_.find(key);
  return it != value_.end() && !(nulls_ == Nulls::absent && it->is_null());
}

const json* SectionReader::find(const char* key) {
  read_.emplace_back(key);
  const auto it = value_.find(key);
  if (it == value_.end() || (nulls_ == Nulls::absent && it->is_null())) return nullptr;
  return &*it;
}

void SectionReader::boolean(const char* key, bool& out) {
  if (const json* v = find(key)) {
    if (!v->is_boolean()) fail(key, "must be true or false, got " + v->dump());
    out = v->get<bool>();
  }
}

std::optional<double> SectionReader::number_at(const char* key, double lo, double hi, Lower lower) {
  const json* v = find(key);
  if (!v) return std::nullopt;
  if (!v->is_number()) fail(key, "must be a number, got " + v->dump());
  const double d = v->get<double>();
  if (!std::isfinite(d)) fail(key, "must be finite");
  if (lower == Lower::exclusive && d <= lo) fail(key, "must be greater than " + bound(lo) + ", got " + v->dump());
  if (d < lo) fail(key, "must be at least " + bound(lo) + ", got " + v->dump());
  if (d > hi) fail(key, "must be at most " + bound(hi) + ", got " + v->dump());
  return d;
}

void SectionReader::number(const char* key, double& out, double lo, double hi, Lower lower) {
  if (const auto d = number_at(key, lo, hi, lower)) out = *d;
}

void SectionReader::number(const char* key, float& out, double lo, double hi, Lower lower) {
  if (const auto d = number_at(key, lo, hi, lower)) out = static_cast<float>(*d);
}

void SectionReader::optional_number(const char* key, std::optional<double>& out, double lo, double hi, Lower lower) {
  const auto it = value_.find(key);
  if (it != value_.end() && it->is_null()) {
    read_.emplace_back(key);
    out.reset();
    return;
  }
  if (const auto d = number_at(key, lo, hi, lower)) out = *d;
}

std::optional<long long> SectionReader::integer_at(const char* key, long long lo, long long hi) {
  const json* v = find(key);
  if (!v) return std::nullopt;
  // A float with an integral value (3.0) is an integer in JSON Schema, but not in nlohmann's
  // is_number_integer(); the schema fragments say "integer", and 3.0 there is a slip worth naming.
  if (!v->is_number_integer()) fail(key, "must be an integer, got " + v->dump());
  // Unsigned values beyond long long would wrap in get<long long>(); they are out of every range.
  if (v->is_number_unsigned() && v->get<unsigned long long>() > static_cast<unsigned long long>(hi))
    fail(key, "must be at most " + std::to_string(hi) + ", got " + v->dump());
  const auto i = v->get<long long>();
  if (i < lo) fail(key, "must be at least " + std::to_string(lo) + ", got " + v->dump());
  if (i > hi) fail(key, "must be at most " + std::to_string(hi) + ", got " + v->dump());
  return i;
}

void SectionReader::millis(const char* key, std::chrono::milliseconds& out, long long lo, long long hi) {
  if (const auto v = integer_at(key, lo, hi)) out = std::chrono::milliseconds(*v);
}

void SectionReader::string(const char* key, std::string& out) {
  if (const json* v = find(key)) {
    if (!v->is_string()) fail(key, "must be a string, got " + v->dump());
    if (v->get_ref<const std::string&>().empty()) fail(key, "must not be empty");
    out = v->get<std::string>();
  }
}

void SectionReader::nullable_string(const char* key, std::string& out) {
  const auto it = value_.find(key);
  if (it != value_.end() && it->is_null()) {
    read_.emplace_back(key);
    out.clear();
    return;
  }
  if (const json* v = find(key)) {
    if (!v->is_string()) fail(key, "must be a string or null, got " + v->dump());
    if (v->get_ref<const std::string&>().empty()) fail(key, "must not be empty (null = not configured)");
    out = v->get<std::string>();
  }
}

const std::string* SectionReader::name_at(const char* key, std::string_view names) {
  const json* v = find(key);
  if (!v) return nullptr;
  if (!v->is_string()) fail(key, "must be one of " + std::string(names) + ", got " + v->dump());
  return &v->get_ref<const std::string&>();
}

void SectionReader::fail_choice(const char* key, const std::string& got, std::string_view names) const {
  fail(key, "must be one of " + std::string(names) + ", got \"" + got + "\"");
}

void SectionReader::one_of(const char* key, std::string& out, const std::vector<std::string_view>& names) {
  std::string list;
  for (const auto n : names) list += (list.empty() ? "" : ", ") + std::string(n);
  if (const std::string* s = name_at(key, list)) {
    if (std::find(names.begin(), names.end(), std::string_view(*s)) == names.end()) fail_choice(key, *s, list);
    out = *s;
  }
}

void SectionReader::section(const char* key, const std::function<void(SectionReader&)>& read) {
  if (const json* v = find(key)) {
    SectionReader child(*v, dotted(key), nulls_);
    read(child);
    child.finish();
  }
}

void SectionReader::finish() const {
  for (const auto& [key, v] : value_.items())
    if (std::find(read_.begin(), read_.end(), key) == read_.end()) fail(key, "unknown key");
}

}  // namespace minder::server
