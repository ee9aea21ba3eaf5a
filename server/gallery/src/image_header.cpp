#include <minder/server/image_header.hpp>

#include <cstdint>

namespace minder::server {

namespace {

std::uint32_t be(std::string_view b, std::size_t at, int n) {
  std::uint32_t v = 0;
  for (int i = 0; i < n; ++i) v = (v << 8) | static_cast<unsigned char>(b[at + static_cast<std::size_t>(i)]);
  return v;
}

std::optional<ImageSize> checked(std::uint32_t w, std::uint32_t h) {
  if (w == 0 || h == 0 || w > 0x7fffffff || h > 0x7fffffff) return std::nullopt;
  return ImageSize{static_cast<int>(w), static_cast<int>(h)};
}

// PNG: the signature, then the IHDR chunk must come first (PNG spec 5.6).
std::optional<ImageSize> png_size(std::string_view b) {
  constexpr std::string_view kSignature("\x89PNG\r\n\x1a\n", 8);
  if (b.size() < 24 || b.substr(0, 8) != kSignature || b.substr(12, 4) != "IHDR") return std::nullopt;
  return checked(be(b, 16, 4), be(b, 20, 4));
}

// JPEG: walk the marker segments up to the first start-of-frame (SOF0–SOF15 but DHT C4, JPG C8
// and DAC CC, which share the range), whose payload holds precision, height and width.
std::optional<ImageSize> jpeg_size(std::string_view b) {
  if (b.size() < 4 || static_cast<unsigned char>(b[0]) != 0xFF || static_cast<unsigned char>(b[1]) != 0xD8)
    return std::nullopt;
  std::size_t at = 2;
  while (at + 4 <= b.size()) {
    if (static_cast<unsigned char>(b[at]) != 0xFF) return std::nullopt;
    const unsigned marker = static_cast<unsigned char>(b[at + 1]);
    if (marker == 0xFF) {  // fill byte before a marker
      ++at;
      continue;
    }
    if (marker == 0x01 || (marker >= 0xD0 && marker <= 0xD8)) {  // standalone markers
      at += 2;
      continue;
    }
    if (marker == 0xDA || marker == 0xD9) return std::nullopt;  // scan data or end before any frame
    const std::uint32_t length = be(b, at + 2, 2);
    if (length < 2) return std::nullopt;
    const bool sof = marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
    if (sof) {
      if (length < 7 || at + 9 > b.size()) return std::nullopt;
      return checked(be(b, at + 7, 2), be(b, at + 5, 2));
    }
    at += 2 + length;
  }
  return std::nullopt;
}

}  // namespace

std::optional<ImageSize> image_size_from_header(std::string_view bytes) {
  if (auto s = png_size(bytes)) return s;
  return jpeg_size(bytes);
}

}  // namespace minder::server
