#include <minder/server/config/config_schema.hpp>
#include <minder/server/config/section_reader.hpp>

#include <gtest/gtest.h>

#include <functional>

namespace ms = minder::server;
using nlohmann::json;

namespace {

// The schema every test reads against: the reader takes bounds, enums and defaults from it.
const json& test_schema() {
  static const json schema = json::parse(R"({"type": "object", "properties": {
    "x": {"type": "number", "exclusiveMinimum": 1, "maximum": 2, "default": 1.5},
    "n": {"type": "integer", "minimum": 0, "maximum": 9, "default": 4},
    "k": {"type": "integer", "enum": [1, 3, 5], "default": 3},
    "b": {"type": "boolean", "default": false},
    "s": {"type": "string", "enum": ["a", "b"], "default": "a"},
    "label": {"type": ["string", "null"], "default": null},
    "o": {"type": ["number", "null"], "default": null},
    "baud": {"type": ["integer", "null"], "default": null},
    "ms": {"type": "integer", "minimum": 0, "maximum": 1000, "default": 100},
    "inner": {"type": "object", "properties": {"name": {"type": "string", "enum": ["a", "b"], "default": "b"}}},
    "part": {"type": ["object", "null"], "default": null, "properties": {}}}})");
  return schema;
}

// Reads every key of test_schema().
struct Values {
  double x = 0;
  int n = 0, k = 0;
  bool b = true;
  std::string s, label = "old", name;
  std::optional<double> o = 3.0;
  unsigned baud = 9600;
  std::chrono::milliseconds ms{0};
  bool part_read = false;
};

Values read_all(ms::SectionReader& r) {
  Values v;
  r.number("x", v.x);
  r.integer("n", v.n);
  r.integer("k", v.k);
  r.boolean("b", v.b);
  r.one_of("s", v.s);
  r.nullable_string("label", v.label);
  r.optional_number("o", v.o);
  r.integer("baud", v.baud);
  r.millis("ms", v.ms);
  r.section("inner", [&](ms::SectionReader& i) { i.one_of("name", v.name); });
  r.section("part", [&](ms::SectionReader&) { v.part_read = true; });
  return v;
}

// "key: message" of the ConfigError reading `value` throws, or "" when it does not throw.
std::string error_of(const json& value, const std::function<void(ms::SectionReader&)>& read = read_all,
                     ms::SectionReader::Nulls nulls = ms::SectionReader::Nulls::invalid) {
  try {
    ms::SectionReader r(value, "top", test_schema(), nulls);
    read(r);
    r.finish();
  } catch (const ms::ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(SectionReader, ReadsGivenValuesAndTakesTheSchemaDefaultsForAbsentKeys) {
  const json given = json::parse(R"({"x": 2, "n": 7, "k": 5, "b": true, "s": "b", "label": "x", "o": 1.25,
                                     "baud": 19200, "ms": 250, "inner": {"name": "a"}, "part": {}})");
  ms::SectionReader r(given, "top", test_schema());
  const Values v = read_all(r);
  r.finish();
  EXPECT_DOUBLE_EQ(v.x, 2);
  EXPECT_EQ(v.n, 7);
  EXPECT_EQ(v.k, 5);
  EXPECT_TRUE(v.b);
  EXPECT_EQ(v.s, "b");
  EXPECT_EQ(v.label, "x");
  EXPECT_EQ(v.o, 1.25);
  EXPECT_EQ(v.baud, 19200u);
  EXPECT_EQ(v.ms.count(), 250);
  EXPECT_EQ(v.name, "a");
  EXPECT_TRUE(v.part_read);

  const json empty = json::object();
  ms::SectionReader d(empty, "top", test_schema());
  const Values w = read_all(d);
  d.finish();
  EXPECT_DOUBLE_EQ(w.x, 1.5);
  EXPECT_EQ(w.n, 4);
  EXPECT_EQ(w.k, 3);
  EXPECT_FALSE(w.b);
  EXPECT_EQ(w.s, "a");
  EXPECT_EQ(w.label, "") << "a null default clears a nullable string";
  EXPECT_FALSE(w.o.has_value()) << "a null default resets an optional number";
  EXPECT_EQ(w.baud, 9600u) << "a null default keeps a plain destination";
  EXPECT_EQ(w.ms.count(), 100);
  EXPECT_EQ(w.name, "b") << "an absent section reads its defaults";
  EXPECT_FALSE(w.part_read) << "an absent part whose default is null is not read";
}

TEST(SectionReader, ErrorsNameTheDottedKeyAndSayWhyWithTheSchemaBounds) {
  EXPECT_EQ(error_of(json{{"x", 1}}), "top.x: must be greater than 1, got 1");
  EXPECT_EQ(error_of(json{{"x", 2.5}}), "top.x: must be at most 2, got 2.5");
  EXPECT_EQ(error_of(json{{"x", "1.5"}}), "top.x: must be a number, got \"1.5\"");
  EXPECT_EQ(error_of(json{{"n", 1.5}}), "top.n: must be an integer, got 1.5");
  EXPECT_EQ(error_of(json{{"n", 18446744073709551615ull}}), "top.n: must be at most 9, got 18446744073709551615");
  EXPECT_EQ(error_of(json{{"n", -1}}), "top.n: must be at least 0, got -1");
  EXPECT_EQ(error_of(json{{"k", 4}}), "top.k: must be one of 1, 3, 5, got 4");
  EXPECT_EQ(error_of(json{{"s", "c"}}), "top.s: must be one of a, b, got \"c\"");
  EXPECT_EQ(error_of(json{{"label", ""}}), "top.label: must not be empty (null = not configured)");
  EXPECT_EQ(error_of(json{{"inner", {{"typo", 1}}}}), "top.inner.typo: unknown key");
  EXPECT_EQ(error_of(json{{"inner", 3}}), "top.inner: must be an object");
  EXPECT_EQ(error_of(json{{"extra", 1}}), "top.extra: unknown key");
}

TEST(SectionReader, NullIsATypeErrorUnlessTheReaderTreatsItAsAbsent) {
  EXPECT_EQ(error_of(json{{"n", nullptr}}), "top.n: must be an integer, got null");
  EXPECT_EQ(error_of(json{{"n", nullptr}}, read_all, ms::SectionReader::Nulls::absent), "");
  EXPECT_EQ(error_of(json{{"label", nullptr}, {"o", nullptr}}), "") << "nullable getters take null";
}

TEST(SectionReader, AReaderThatDisagreesWithTheSchemaIsAnError) {
  int n = 0;
  double x = 0;
  std::string s;
  EXPECT_EQ(error_of(json::object(), [&](ms::SectionReader& r) { r.integer("missing", n); }),
            "top.missing: is read but not in the config schema");
  EXPECT_EQ(error_of(json::object(), [&](ms::SectionReader& r) { r.integer("x", n); }),
            "top.x: is read as integer but the config schema says \"number\"");
  EXPECT_EQ(error_of(json::object(), [&](ms::SectionReader& r) { r.one_of("label", s); }),
            "top.label: is read as a name but the config schema gives no enum");
  EXPECT_EQ(error_of(json::object(), [&](ms::SectionReader& r) { r.number("x", x); }),
            "top.b: is in the config schema but no reader reads it");  // the first unread key, by name
}

TEST(SectionReader, APathTheConfigSchemaLacksCannotBeRead) {
  const json empty = json::object();
  EXPECT_THROW(ms::SectionReader(empty, "no_such_section"), ms::ConfigError);
  EXPECT_NO_THROW(ms::SectionReader(empty, "control"));
}

TEST(SectionReader, ReadsAStringListOrItsSchemaDefaultNamingABadItem) {
  const json schema = json::parse(R"({"type": "object", "properties": {
    "names": {"type": "array", "items": {"type": "string"}, "default": ["a"]}}})");
  const auto read = [&](const json& value) {
    std::vector<std::string> names{"kept"};
    ms::SectionReader r(value, "top", schema);
    r.strings("names", names);
    r.finish();
    return names;
  };
  EXPECT_EQ(read(json::object()), std::vector<std::string>{"a"});
  EXPECT_EQ(read(json{{"names", {"x", "y"}}}), (std::vector<std::string>{"x", "y"}));
  EXPECT_EQ(read(json{{"names", json::array()}}), std::vector<std::string>{});
  const auto error = [&](const json& value) {
    try {
      (void)read(value);
    } catch (const ms::ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error(json{{"names", "x"}}), "top.names: must be an array of strings, got \"x\"");
  EXPECT_EQ(error(json{{"names", {"x", 3}}}), "top.names[1]: must be a string, got 3");
  EXPECT_EQ(error(json{{"names", {""}}}), "top.names[0]: must not be empty");
}

TEST(SectionReader, TheWholeDocumentIsReadWithUndottedKeys) {
  const json document = {{"log_level", "loud"}};
  ms::SectionReader r(document, "");
  std::string level;
  try {
    r.one_of("log_level", level);
    ADD_FAILURE() << "an unknown level was read";
  } catch (const ms::ConfigError& e) {
    EXPECT_EQ(e.key, "log_level");
  }
}
