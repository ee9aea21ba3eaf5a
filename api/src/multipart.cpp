#include <minder/api/multipart.hpp>

#include <minder/api/error.hpp>

#include <algorithm>
#include <cctype>

namespace minder::api {

namespace {

using boost::beast::http::status;

[[noreturn]] void bad(const std::string& why) { throw ApiError(status::bad_request, "bad_multipart", why); }
[[noreturn]] void too_large(const std::string& why) { throw ApiError(status::payload_too_large, "payload_too_large", why); }

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return std::tolower(c); });
  return out;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

// RFC 2046 bchars: DIGIT / ALPHA / ' ( ) + _ , - . / : = ? and space (not last).
bool boundary_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || std::string_view("'()+_,-./:=? ").find(c) != std::string_view::npos;
}

// `key=value; key="quoted \" value"` after the first ';' of a header value: the value of
// `wanted` (lower-case key), if present. A malformed parameter list is refused.
std::optional<std::string> parameter(std::string_view value, std::string_view wanted, const char* header) {
  std::size_t pos = value.find(';');
  while (pos != std::string_view::npos && pos < value.size()) {
    ++pos;  // past ';'
    while (pos < value.size() && (value[pos] == ' ' || value[pos] == '\t')) ++pos;
    if (pos >= value.size()) break;
    const std::size_t eq = value.find('=', pos);
    if (eq == std::string_view::npos) bad(std::string(header) + ": parameter without '='");
    const std::string key = lower(trim(value.substr(pos, eq - pos)));
    std::string v;
    pos = eq + 1;
    if (pos < value.size() && value[pos] == '"') {
      for (++pos;; ++pos) {
        if (pos >= value.size()) bad(std::string(header) + ": unterminated quoted string");
        if (value[pos] == '"') break;
        if (value[pos] == '\\' && pos + 1 < value.size()) ++pos;
        v += value[pos];
      }
      ++pos;
      while (pos < value.size() && (value[pos] == ' ' || value[pos] == '\t')) ++pos;
      if (pos < value.size() && value[pos] != ';') bad(std::string(header) + ": text after a quoted string");
    } else {
      const std::size_t end = std::min(value.find(';', pos), value.size());
      v = std::string(trim(value.substr(pos, end - pos)));
      pos = end;
    }
    if (key == wanted) return v;
    pos = value.find(';', pos);
  }
  return std::nullopt;
}

// The header block [begin, end) of one part (lines without their CRLF) into `part`.
void read_headers(std::string_view block, MultipartPart& part) {
  bool disposition = false;
  part.content_type = "text/plain";
  std::size_t pos = 0;
  while (pos < block.size()) {
    const std::size_t eol = block.find("\r\n", pos);
    const std::string_view line = block.substr(pos, (eol == std::string_view::npos ? block.size() : eol) - pos);
    pos = eol == std::string_view::npos ? block.size() : eol + 2;
    if (line.find('\n') != std::string_view::npos || line.find('\r') != std::string_view::npos)
      bad("part headers must end lines with CRLF");
    if (!line.empty() && (line.front() == ' ' || line.front() == '\t')) bad("folded part header lines are not accepted");
    const std::size_t colon = line.find(':');
    if (colon == std::string_view::npos || colon == 0) bad("part header line without a name: '" + std::string(line) + "'");
    const std::string name = lower(trim(line.substr(0, colon)));
    const std::string_view value = trim(line.substr(colon + 1));
    if (name == "content-disposition") {
      if (lower(trim(value.substr(0, value.find(';')))) != "form-data") bad("Content-Disposition must be form-data");
      const auto field = parameter(value, "name", "Content-Disposition");
      if (!field || field->empty()) bad("Content-Disposition needs a name");
      part.name = *field;
      part.filename = parameter(value, "filename", "Content-Disposition");
      disposition = true;
    } else if (name == "content-type") {
      part.content_type = lower(trim(value.substr(0, value.find(';'))));
    }
  }
  if (!disposition) bad("a part has no Content-Disposition");
}

}  // namespace

std::string multipart_boundary(std::string_view content_type) {
  if (lower(trim(content_type.substr(0, content_type.find(';')))) != "multipart/form-data")
    bad("not multipart/form-data");
  const auto b = parameter(content_type, "boundary", "Content-Type");
  if (!b || b->empty()) bad("Content-Type has no boundary");
  if (b->size() > 70) bad("the boundary is longer than 70 characters");
  if (!std::all_of(b->begin(), b->end(), boundary_char) || b->back() == ' ')
    bad("the boundary has characters RFC 2046 does not allow");
  return *b;
}

std::vector<MultipartPart> parse_multipart(std::string_view body, std::string_view boundary,
                                           const MultipartLimits& limits) {
  const std::string dash = "--" + std::string(boundary);
  const std::string delimiter = "\r\n" + dash;
  // The first delimiter opens the body or ends the preamble.
  std::size_t pos;
  if (body.substr(0, dash.size()) == dash) {
    pos = dash.size();
  } else {
    const std::size_t d = body.find(delimiter);
    if (d == std::string_view::npos) bad("no boundary delimiter in the body");
    pos = d + delimiter.size();
  }
  std::vector<MultipartPart> parts;
  for (;;) {
    // After a delimiter: "--" closes; otherwise optional padding, then CRLF.
    if (body.substr(pos, 2) == "--") {
      if (parts.empty()) bad("the body holds no parts");
      return parts;
    }
    while (pos < body.size() && (body[pos] == ' ' || body[pos] == '\t')) ++pos;
    if (body.substr(pos, 2) != "\r\n") bad("a boundary delimiter must be followed by CRLF or \"--\"");
    pos += 2;
    if (parts.size() == limits.max_parts) too_large("more than " + std::to_string(limits.max_parts) + " parts");

    // Headers up to the empty line (which may come first: a part without headers).
    std::size_t header_end;
    if (body.substr(pos, 2) == "\r\n") {
      header_end = pos;
    } else {
      header_end = body.find("\r\n\r\n", pos);
      if (header_end == std::string_view::npos) bad("a part's headers are not closed by an empty line");
    }
    if (header_end - pos > limits.max_header_bytes)
      too_large("part headers over " + std::to_string(limits.max_header_bytes) + " bytes");
    MultipartPart part;
    read_headers(body.substr(pos, header_end - pos), part);
    pos = header_end + (header_end == pos ? 2 : 4);

    const std::size_t end = body.find(delimiter, pos);
    if (end == std::string_view::npos) bad("the body ends inside a part (no closing boundary)");
    if (end - pos > limits.max_part_bytes)
      too_large("part '" + part.name + "' is over " + std::to_string(limits.max_part_bytes) + " bytes");
    part.body = std::string(body.substr(pos, end - pos));
    parts.push_back(std::move(part));
    pos = end + delimiter.size();
  }
}

}  // namespace minder::api
