#include <minder/hardware/codec/scip2.hpp>

#include <cstdio>

namespace minder::hw::scip2 {

char checksum(std::string_view text) {
  unsigned sum = 0;
  for (const char c : text) sum += static_cast<unsigned char>(c);
  return static_cast<char>((sum & 0x3F) + 0x30);
}

std::string encode(std::uint32_t value, int chars) {
  std::string s;
  for (int i = chars - 1; i >= 0; --i) s.push_back(static_cast<char>(((value >> (6 * i)) & 0x3F) + 0x30));
  return s;
}

std::optional<std::uint32_t> decode(std::string_view chars) {
  std::uint32_t v = 0;
  for (const char c : chars) {
    if (c < 0x30 || c > 0x6F) return std::nullopt;
    v = (v << 6) | static_cast<std::uint32_t>(c - 0x30);
  }
  return v;
}

std::optional<std::string_view> checked_payload(std::string_view line) {
  if (line.size() < 2) return std::nullopt;
  const std::string_view payload = line.substr(0, line.size() - 1);
  const char sum = line.back();
  if (checksum(payload) == sum) return payload;
  if (payload.back() == ';' && checksum(payload.substr(0, payload.size() - 1)) == sum)
    return payload.substr(0, payload.size() - 1);
  return std::nullopt;
}

std::string with_sum(std::string_view text) {
  std::string s(text);
  s.push_back(checksum(text));
  return s;
}

namespace {
std::string digits(int v, int width) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%0*d", width, v);
  return buf;
}
}  // namespace

std::string get_scan(int start, int end, int cluster, bool three_char) {
  return std::string(three_char ? "GD" : "GS") + digits(start, 4) + digits(end, 4) + digits(cluster, 2) + "\n";
}

std::string continuous_scan(int start, int end, int cluster, int interval, int scans, bool three_char) {
  return std::string(three_char ? "MD" : "MS") + digits(start, 4) + digits(end, 4) + digits(cluster, 2) +
         digits(interval, 1) + digits(scans, 2) + "\n";
}

std::optional<Response> parse_response(std::string_view block) {
  std::vector<std::string_view> raw;
  while (!block.empty()) {
    const auto lf = block.find('\n');
    raw.push_back(block.substr(0, lf));
    if (lf == std::string_view::npos) break;
    block.remove_prefix(lf + 1);
  }
  if (raw.size() < 2 || raw[0].size() < 2) return std::nullopt;
  Response r;
  r.echo = std::string(raw[0]);
  // Status is "ss" + sum; some replies to bad commands omit the sum, which we do not accept. The
  // ';' convention of parameter lines does not apply here: "0;" + sum is not a status.
  if (raw[1].size() != 3) return std::nullopt;
  const auto status = checked_payload(raw[1]);
  if (!status || status->size() != 2) return std::nullopt;
  r.status = std::string(*status);
  for (std::size_t i = 2; i < raw.size(); ++i) {
    const auto p = checked_payload(raw[i]);
    if (!p) return std::nullopt;
    r.lines.emplace_back(*p);
  }
  return r;
}

std::map<std::string, std::string> parse_fields(const Response& r) {
  std::map<std::string, std::string> out;
  for (const auto& line : r.lines) {
    const auto colon = line.find(':');
    if (colon == std::string::npos) continue;
    std::string value = line.substr(colon + 1);
    if (!value.empty() && value.back() == ';') value.pop_back();
    out[line.substr(0, colon)] = value;
  }
  return out;
}

std::optional<ScanValues> decode_scan(const Response& r, int chars_per_value) {
  if (r.lines.empty() || r.lines[0].size() != 4 || chars_per_value < 2 || chars_per_value > 3) return std::nullopt;
  ScanValues s;
  const auto ts = decode(r.lines[0]);
  if (!ts) return std::nullopt;
  s.timestamp_ms = *ts;
  std::string data;
  for (std::size_t i = 1; i < r.lines.size(); ++i) {
    if (r.lines[i].size() > kMaxLinePayload) return std::nullopt;
    data += r.lines[i];
  }
  const auto n = static_cast<std::size_t>(chars_per_value);
  if (data.size() % n != 0) return std::nullopt;
  s.values.reserve(data.size() / n);
  for (std::size_t i = 0; i < data.size(); i += n) {
    const auto v = decode(std::string_view(data).substr(i, n));
    if (!v) return std::nullopt;
    s.values.push_back(*v);
  }
  return s;
}

std::vector<std::string> Framer::feed(std::string_view text) {
  std::vector<std::string> out;
  for (const char c : text) {
    if (skipping_) {
      ++discarded_;
      if (c == '\n' && skip_last_lf_) skipping_ = false;
      skip_last_lf_ = c == '\n';
      continue;
    }
    if (c == '\n' && (partial_.empty() || partial_.back() == '\n')) {
      // An empty line ends a block; a lone LF between blocks is the host's flush echo, ignore it.
      if (!partial_.empty()) {
        partial_.pop_back();
        out.push_back(std::move(partial_));
      } else {
        ++discarded_;
      }
      partial_.clear();
      continue;
    }
    partial_.push_back(c);
    if (partial_.size() > kMaxResponse) {
      discarded_ += partial_.size();
      partial_.clear();
      skipping_ = true;
      skip_last_lf_ = c == '\n';
    }
  }
  return out;
}

}  // namespace minder::hw::scip2
