#include <minder/server/config/section_reader.hpp>

#include <gtest/gtest.h>

#include <functional>

namespace ms = minder::server;
using nlohmann::json;

namespace {

// "key: message" of the ConfigError `read` throws, or "" when it does not throw.
std::string error_of(const json& value, const std::function<void(ms::SectionReader&)>& read,
                     ms::SectionReader::Nulls nulls = ms::SectionReader::Nulls::invalid) {
  try {
    ms::SectionReader r(value, "top", nulls);
    read(r);
    r.finish();
  } catch (const ms::ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(SectionReader, ReadsTypedValuesAndKeepsDefaultsForAbsentKeys) {
  double x = 1.5, kept = 7;
  int n = 0;
  bool b = false;
  std::string s = "old", name;
  std::optional<double> o = 3.0;
  std::chrono::milliseconds ms{0};
  const json v = json::parse(R"({"x": 2.5, "n": 4, "b": true, "s": "new", "o": null, "ms": 250,
                                 "inner": {"name": "b"}})");
  ms::SectionReader r(v, "top");
  r.number("x", x, 0, 10);
  r.number("kept", kept, 0, 10);
  r.integer("n", n, 0, 10);
  r.boolean("b", b);
  r.string("s", s);
  r.optional_number("o", o, 0, 10);
  r.millis("ms", ms, 0, 1000);
  r.section("inner", [&](ms::SectionReader& i) { i.one_of("name", name, {"a", "b"}); });
  r.finish();
  EXPECT_DOUBLE_EQ(x, 2.5);
  EXPECT_DOUBLE_EQ(kept, 7);
  EXPECT_EQ(n, 4);
  EXPECT_TRUE(b);
  EXPECT_EQ(s, "new");
  EXPECT_FALSE(o.has_value());
  EXPECT_EQ(ms.count(), 250);
  EXPECT_EQ(name, "b");
}

TEST(SectionReader, ErrorsNameTheDottedKeyAndSayWhy) {
  double x = 0;
  int n = 0;
  std::string s;
  const auto number = [&](ms::SectionReader& r) { r.number("x", x, 1, 2, ms::SectionReader::Lower::exclusive); };
  EXPECT_EQ(error_of(json{{"x", 1}}, number), "top.x: must be greater than 1, got 1");
  EXPECT_EQ(error_of(json{{"x", 2.5}}, number), "top.x: must be at most 2, got 2.5");
  EXPECT_EQ(error_of(json{{"x", "1.5"}}, number), "top.x: must be a number, got \"1.5\"");
  const auto integer = [&](ms::SectionReader& r) { r.integer("n", n, 0, 9); };
  EXPECT_EQ(error_of(json{{"n", 1.5}}, integer), "top.n: must be an integer, got 1.5");
  EXPECT_EQ(error_of(json{{"n", 18446744073709551615ull}}, integer),
            "top.n: must be at most 9, got 18446744073709551615");
  EXPECT_EQ(error_of(json{{"n", -1}}, integer), "top.n: must be at least 0, got -1");
  EXPECT_EQ(error_of(json{{"s", "c"}}, [&](ms::SectionReader& r) { r.one_of("s", s, {"a", "b"}); }),
            "top.s: must be one of a, b, got \"c\"");
  EXPECT_EQ(error_of(json{{"s", ""}}, [&](ms::SectionReader& r) { r.nullable_string("s", s); }),
            "top.s: must not be empty (null = not configured)");
  EXPECT_EQ(error_of(json{{"inner", {{"typo", 1}}}}, [](ms::SectionReader& r) { r.section("inner", [](auto&) {}); }),
            "top.inner.typo: unknown key");
  EXPECT_EQ(error_of(json{{"inner", 3}}, [](ms::SectionReader& r) { r.section("inner", [](auto&) {}); }),
            "top.inner: must be an object");
  EXPECT_EQ(error_of(json{{"x", 1.5}, {"extra", 1}}, number), "top.extra: unknown key");
}

TEST(SectionReader, NullIsATypeErrorUnlessTheReaderTreatsItAsAbsent) {
  int n = 5;
  const auto read = [&](ms::SectionReader& r) { r.integer("n", n, 0, 9); };
  EXPECT_EQ(error_of(json{{"n", nullptr}}, read), "top.n: must be an integer, got null");
  EXPECT_EQ(error_of(json{{"n", nullptr}}, read, ms::SectionReader::Nulls::absent), "");
  EXPECT_EQ(n, 5);
}
