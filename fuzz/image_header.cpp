// The upload size check: the pixel size of a JPEG or PNG read from its header alone, over
// arbitrary bytes; a size found is always a real one (both sides positive, int-sized).
#include "fuzz_support.hpp"

#include <minder/server/image_header.hpp>

using minder::fuzz::require;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto s = minder::server::image_size_from_header(minder::fuzz::as_text({data, size}));
  if (s) require(s->width > 0 && s->height > 0, "a size found is positive");
  return 0;
}
