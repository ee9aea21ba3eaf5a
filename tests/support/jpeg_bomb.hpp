// A few bytes of JPEG header that declare a width x height image with no data behind them: what a
// decompression bomb looks like to a size check that reads headers.
#pragma once

#include <string>

namespace minder::test {

inline std::string jpeg_header_declaring(int width, int height) {
  std::string b("\xFF\xD8"                      // SOI
                "\xFF\xE0\x00\x04\x00\x00",     // an APP0 segment, to be skipped
                8);
  b += std::string("\xFF\xC0\x00\x11\x08", 5);  // SOF0, length 17, 8-bit samples
  for (int v : {height, width}) {
    b += static_cast<char>((v >> 8) & 0xFF);
    b += static_cast<char>(v & 0xFF);
  }
  b += std::string("\x03\x01\x22\x00\x02\x11\x01\x03\x11\x01", 10);  // three components
  return b;
}

}  // namespace minder::test
