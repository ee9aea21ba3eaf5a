// A small, strict multipart/form-data parser (RFC 7578 over RFC 2046 §5.1) for uploads.
//
// Accepted: a boundary of 1–70 characters from RFC 2046's set (quoted or not) in the
// Content-Type; CRLF line ends; an optional preamble before the first delimiter and an
// epilogue after the close delimiter (both ignored); per part, header lines
// `Name: value` with Content-Disposition `form-data; name="…"` (required, `filename` optional)
// and Content-Type (default text/plain), other headers ignored. Refused, with an ApiError:
//   400 bad_multipart   no or a malformed boundary, a missing close delimiter, bare LF line
//                       ends, a header line without a colon, a part without form-data
//                       disposition or name, a body that is only the close delimiter;
//   413 payload_too_large  more than max_parts parts, a part body over max_part_bytes or
//                       part headers over max_header_bytes.
// A part's body is everything between its header block and the CRLF before the next
// delimiter, byte for byte (binary-safe). Pure functions: thread-safe.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace minder::api {

struct MultipartPart {
  std::string name;                     // the form field
  std::optional<std::string> filename;  // as sent, when the part is a file
  std::string content_type;             // media type without parameters, lower case
  std::string body;
};

struct MultipartLimits {
  std::size_t max_parts = 32;
  std::size_t max_part_bytes = 16u << 20;
  std::size_t max_header_bytes = 8u << 10;  // one part's header block
};

// The boundary parameter of a multipart/form-data Content-Type header value; throws ApiError
// 400 when it is missing or malformed. `content_type` is the header as sent.
[[nodiscard]] std::string multipart_boundary(std::string_view content_type);

// The parts of `body` in order. Throws ApiError as listed above.
[[nodiscard]] std::vector<MultipartPart> parse_multipart(std::string_view body, std::string_view boundary,
                                                         const MultipartLimits& limits = {});

}  // namespace minder::api
