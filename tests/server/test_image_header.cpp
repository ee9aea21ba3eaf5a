// Image sizes read from JPEG and PNG headers alone, before any decoding: encoded images of
// several sizes, a tiny file that declares a huge image, and malformed or other formats.
#include <minder/server/image_header.hpp>

#include "support/jpeg_bomb.hpp"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <string>
#include <vector>

namespace {

using minder::server::image_size_from_header;

std::string encoded(int w, int h, const char* ext) {
  std::vector<uchar> out;
  cv::imencode(ext, cv::Mat(h, w, CV_8UC3, cv::Scalar(20, 140, 200)), out);
  return {out.begin(), out.end()};
}

TEST(ImageHeader, ReadsTheSizeOfEncodedJpegAndPng) {
  for (const char* ext : {".jpg", ".png"})
    for (auto [w, h] : {std::pair{1, 1}, {640, 480}, {37, 1201}}) {
      const auto s = image_size_from_header(encoded(w, h, ext));
      ASSERT_TRUE(s) << ext << " " << w << "x" << h;
      EXPECT_EQ(s->width, w);
      EXPECT_EQ(s->height, h);
    }
}

TEST(ImageHeader, ATinyJpegCanDeclareAHugeImage) {
  const std::string bomb = minder::test::jpeg_header_declaring(60000, 50000);
  EXPECT_LT(bomb.size(), 40u);
  const auto s = image_size_from_header(bomb);
  ASSERT_TRUE(s);
  EXPECT_EQ(s->width, 60000);
  EXPECT_EQ(s->height, 50000);
}

TEST(ImageHeader, NothingForOtherFormatsAndBrokenHeaders) {
  EXPECT_FALSE(image_size_from_header(""));
  EXPECT_FALSE(image_size_from_header(std::string(4000, 'B')));
  EXPECT_FALSE(image_size_from_header(encoded(20, 20, ".bmp")));
  const std::string png = encoded(20, 20, ".png");
  EXPECT_FALSE(image_size_from_header(png.substr(0, 20))) << "truncated IHDR";
  const std::string jpg = encoded(20, 20, ".jpg");
  EXPECT_FALSE(image_size_from_header(jpg.substr(0, 30))) << "cut before the frame header";
  std::string zero = png;
  zero[16] = zero[17] = zero[18] = zero[19] = '\0';
  EXPECT_FALSE(image_size_from_header(zero)) << "zero width";
}

}  // namespace
