// The pixel size of a JPEG or PNG image read from its header alone, so an upload can be refused
// for its size before anything is decoded (a small file can declare a gigapixel image).
// Returns nothing for other formats and for headers that are truncated or malformed.
// Pure; thread-safe.
#pragma once

#include <optional>
#include <string_view>

namespace minder::server {

struct ImageSize {
  int width = 0;
  int height = 0;
};

[[nodiscard]] std::optional<ImageSize> image_size_from_header(std::string_view bytes);

}  // namespace minder::server
