// Hokuyo SCIP 2.0: line checksums, 6-bit character encoding, command builders, response parsing
// and a stream framer. Pure functions over text; no I/O.
//
// A response is `echo LF status sum LF [line sum LF]… LF`. Data lines carry ≤ 64 payload characters;
// a multi-character value may straddle two lines, so data lines are concatenated before decoding.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace minder::hw::scip2 {

inline constexpr std::size_t kMaxLinePayload = 64;
inline constexpr std::size_t kMaxResponse = 8192;  // a full URG-04LX GD scan is ~2.4 kB

// Sum of the bytes, & 0x3F, + 0x30.
[[nodiscard]] char checksum(std::string_view text);
// `value` in `chars` characters of 6 bits each, big-endian.
[[nodiscard]] std::string encode(std::uint32_t value, int chars);
// nullopt when a character is outside 0x30..0x6F.
[[nodiscard]] std::optional<std::uint32_t> decode(std::string_view chars);

// Checks `payload + sum` and returns the payload. Parameter lines (`NAME:value;s`) are accepted
// with the sum over the text before ';' (URG-04LX) or including it (newer sensors).
[[nodiscard]] std::optional<std::string_view> checked_payload(std::string_view line);
// `text + checksum(text)`.
[[nodiscard]] std::string with_sum(std::string_view text);

// Scan request `GD`/`MD` (3-char values) or `GS`/`MS` (2-char); steps are 4 digits, cluster 2.
[[nodiscard]] std::string get_scan(int start, int end, int cluster, bool three_char = true);
[[nodiscard]] std::string continuous_scan(int start, int end, int cluster, int interval, int scans,
                                          bool three_char = true);

struct Response {
  std::string echo;                // the command line as echoed (for MD scans: remaining-scan count inside)
  std::string status;              // two characters, e.g. "00", "99"
  std::vector<std::string> lines;  // following lines, checksum verified and removed
};

// Parses one response block (lines separated by LF; the terminating empty line already cut off).
// nullopt when the status line or any data line fails its checksum.
[[nodiscard]] std::optional<Response> parse_response(std::string_view block);

// `NAME:value` lines (PP / VV / II) as a map.
[[nodiscard]] std::map<std::string, std::string> parse_fields(const Response& r);

struct ScanValues {
  std::uint32_t timestamp_ms = 0;
  std::vector<std::uint32_t> values;  // raw distances in mm; < 20 are sensor error codes
};

// lines[0] = timestamp (4 chars), lines[1..] = concatenated data of `chars_per_value` values.
[[nodiscard]] std::optional<ScanValues> decode_scan(const Response& r, int chars_per_value);

// Splits a character stream at empty lines. Blocks longer than kMaxResponse are discarded and counted.
class Framer {
 public:
  std::vector<std::string> feed(std::string_view text);
  [[nodiscard]] std::uint64_t discarded() const { return discarded_; }

 private:
  std::string partial_;
  bool skipping_ = false;  // inside an oversized block: drop until its terminating empty line
  bool skip_last_lf_ = false;
  std::uint64_t discarded_ = 0;
};

}  // namespace minder::hw::scip2
