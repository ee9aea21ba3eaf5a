// multipart/form-data: the boundary of a Content-Type header (the input up to its first NUL) and
// the parts of a body (the rest), under small limits; every failure is an ApiError 400 or 413
// and every part's body is a piece of the request body.
#include "fuzz_support.hpp"

#include <minder/api/error.hpp>
#include <minder/api/multipart.hpp>

using namespace minder::api;
using minder::fuzz::require;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto [header, body] = minder::fuzz::split_at_nul(minder::fuzz::as_text({data, size}));
  const MultipartLimits limits{8, 4096, 512};
  try {
    const std::string boundary = multipart_boundary(header);
    require(!boundary.empty() && boundary.size() <= 70, "a boundary has 1..70 characters");
    const auto parts = parse_multipart(body, boundary, limits);
    require(parts.size() <= limits.max_parts, "no more parts than the limit");
    for (const auto& p : parts) {
      require(!p.name.empty(), "every part has a name");
      require(p.body.size() <= limits.max_part_bytes, "no part over the limit");
      require(body.find(p.body) != std::string_view::npos, "a part's body is a piece of the request body");
    }
  } catch (const ApiError& e) {
    require(e.status == boost::beast::http::status::bad_request || e.status == boost::beast::http::status::payload_too_large,
            "refusals are 400 or 413");
  }
  return 0;
}
