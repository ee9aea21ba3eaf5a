// URL handling: percent-decoding (path and query form) and path splitting; encoding a decoded
// string and decoding it again gives it back.
#include "fuzz_support.hpp"

#include <minder/api/router.hpp>

#include <string>

using namespace minder::api;
using minder::fuzz::require;

namespace {

std::string encode_all(const std::string& s) {
  static const char* kHex = "0123456789ABCDEF";
  std::string out;
  for (const unsigned char c : s) {
    out.push_back('%');
    out.push_back(kHex[c >> 4]);
    out.push_back(kHex[c & 0x0F]);
  }
  return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = minder::fuzz::as_text({data, size});
  for (const bool plus_is_space : {false, true}) {
    const auto decoded = percent_decode(text, plus_is_space);
    if (!decoded) continue;
    require(decoded->size() <= text.size(), "decoding never grows the text");
    require(decoded->find('\0') == std::string::npos || text.find('\0') != std::string_view::npos,
            "an encoded NUL is refused");
    if (decoded->find('\0') == std::string::npos) {
      const auto again = percent_decode(encode_all(*decoded), plus_is_space);
      require(again && *again == *decoded, "decoding undoes encoding");
    }
  }
  std::size_t length = 0;
  for (const auto& segment : split_path(std::string(text))) {
    require(!segment.empty() && segment.find('/') == std::string::npos, "segments are non-empty, without '/'");
    length += segment.size();
  }
  require(length <= size, "segments come from the path");
  return 0;
}
