#include <minder/api/multipart.hpp>

#include <minder/api/error.hpp>

#include <gtest/gtest.h>

#include <functional>

namespace ma = minder::api;
using boost::beast::http::status;

namespace {

// The status and code a parse fails with; 200 when it does not fail.
std::pair<status, std::string> failure(const std::function<void()>& f) {
  try {
    f();
  } catch (const ma::ApiError& e) {
    return {e.status, e.code};
  }
  return {status::ok, ""};
}

std::pair<status, std::string> parse_failure(const std::string& body, const ma::MultipartLimits& limits = {}) {
  return failure([&] { (void)ma::parse_multipart(body, "XyZ", limits); });
}

const std::pair<status, std::string> kBad{status::bad_request, "bad_multipart"};
const std::pair<status, std::string> kTooLarge{status::payload_too_large, "payload_too_large"};

std::string part(const std::string& disposition, const std::string& type, const std::string& body) {
  return "--XyZ\r\nContent-Disposition: " + disposition + (type.empty() ? "" : "\r\nContent-Type: " + type) +
         "\r\n\r\n" + body + "\r\n";
}

}  // namespace

TEST(MultipartBoundary, ReadsPlainAndQuotedBoundaries) {
  EXPECT_EQ(ma::multipart_boundary("multipart/form-data; boundary=----abc123"), "----abc123");
  EXPECT_EQ(ma::multipart_boundary("Multipart/Form-Data;charset=utf-8; BOUNDARY=\"a b:c\""), "a b:c");
}

TEST(MultipartBoundary, RefusesMissingLongOrInvalidBoundaries) {
  EXPECT_EQ(failure([] { (void)ma::multipart_boundary("multipart/form-data"); }), kBad);
  EXPECT_EQ(failure([] { (void)ma::multipart_boundary("multipart/form-data; boundary="); }), kBad);
  EXPECT_EQ(failure([] { (void)ma::multipart_boundary("multipart/form-data; boundary=" + std::string(71, 'a')); }), kBad);
  EXPECT_EQ(failure([] { (void)ma::multipart_boundary("multipart/form-data; boundary=a{b}"); }), kBad);
  EXPECT_EQ(failure([] { (void)ma::multipart_boundary("multipart/form-data; boundary=\"unterminated"); }), kBad);
  EXPECT_EQ(failure([] { (void)ma::multipart_boundary("multipart/mixed; boundary=abc"); }), kBad);
}

TEST(Multipart, SplitsPartsByteForByte) {
  const std::string binary("\x00\xff\r\n--Xy\r\n\r\n", 12);  // CRLFs and a boundary prefix inside
  const std::string body = "preamble to ignore\r\n" + part(R"(form-data; name="image"; filename="a.png")", "image/PNG", binary) +
                           part(R"(form-data; name="note")", "", "hello") + "--XyZ--\r\nepilogue";
  const auto parts = ma::parse_multipart(body, "XyZ");
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_EQ(parts[0].name, "image");
  EXPECT_EQ(parts[0].filename, "a.png");
  EXPECT_EQ(parts[0].content_type, "image/png");
  EXPECT_EQ(parts[0].body, binary);
  EXPECT_EQ(parts[1].name, "note");
  EXPECT_FALSE(parts[1].filename.has_value());
  EXPECT_EQ(parts[1].content_type, "text/plain");
  EXPECT_EQ(parts[1].body, "hello");
}

TEST(Multipart, ReadsQuotedEscapesAndEmptyBodies) {
  const auto parts = ma::parse_multipart(part(R"(form-data; filename="say \"hi\".jpg"; name="image")", "image/jpeg", "") +
                                             "--XyZ--",
                                         "XyZ");
  ASSERT_EQ(parts.size(), 1u);
  EXPECT_EQ(parts[0].filename, "say \"hi\".jpg");
  EXPECT_TRUE(parts[0].body.empty());
}

TEST(Multipart, RefusesMalformedBodies) {
  const std::string ok = part(R"(form-data; name="image")", "image/png", "x");
  EXPECT_EQ(parse_failure(""), kBad);                                           // no delimiter at all
  EXPECT_EQ(parse_failure("--XyZ--\r\n"), kBad);                                // only the close delimiter
  EXPECT_EQ(parse_failure(ok), kBad);                                           // no close delimiter
  EXPECT_EQ(parse_failure(ok + "--XyZ"), kBad);                                 // delimiter without CRLF or --
  EXPECT_EQ(parse_failure(ok + "--XyZgarbage\r\n"), kBad);                      // a longer boundary
  EXPECT_EQ(parse_failure("--XyZ\nContent-Disposition: form-data; name=\"a\"\n\nx\n--XyZ--"), kBad);  // bare LF
  EXPECT_EQ(parse_failure(part("attachment; name=\"image\"", "", "x") + "--XyZ--"), kBad);
  EXPECT_EQ(parse_failure(part("form-data; filename=\"a\"", "", "x") + "--XyZ--"), kBad);  // no name
  EXPECT_EQ(parse_failure(part("form-data; name", "", "x") + "--XyZ--"), kBad);            // parameter without =
  EXPECT_EQ(parse_failure("--XyZ\r\nContent-Type: image/png\r\n\r\nx\r\n--XyZ--"), kBad);  // no disposition
  EXPECT_EQ(parse_failure("--XyZ\r\nno colon here\r\n\r\nx\r\n--XyZ--"), kBad);
  EXPECT_EQ(parse_failure("--XyZ\r\nContent-Disposition: form-data;\r\n name=\"a\"\r\n\r\nx\r\n--XyZ--"), kBad);  // folded
  EXPECT_EQ(parse_failure("--XyZ\r\nContent-Disposition: form-data; name=\"a\""), kBad);   // headers never closed
}

TEST(Multipart, EnforcesItsLimits) {
  ma::MultipartLimits limits;
  limits.max_parts = 2;
  limits.max_part_bytes = 4;
  limits.max_header_bytes = 100;
  const std::string small = part(R"(form-data; name="image")", "image/png", "1234");
  EXPECT_EQ(parse_failure(small + small + "--XyZ--", limits).first, status::ok);
  EXPECT_EQ(parse_failure(small + small + small + "--XyZ--", limits), kTooLarge);
  EXPECT_EQ(parse_failure(part(R"(form-data; name="image")", "image/png", "12345") + "--XyZ--", limits), kTooLarge);
  EXPECT_EQ(parse_failure(part(R"(form-data; name=")" + std::string(120, 'n') + "\"", "", "1") + "--XyZ--", limits),
            kTooLarge);
}
