// The default detector on one-face photos it was not developed on: a face on the centre of at
// least 99 % of the AT&T crops (faces filling a 92x112 frame, which the LBP proposer alone
// misses about half of: the direct pass finds them) and of the LFW photos (250x250, a centred
// face). Turning the direct pass off must lose AT&T faces, so the test sees the pass at work.
#include <minder/core/detect/factory.hpp>

#include "support/shared_data.hpp"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <filesystem>

namespace mc = minder::core;
namespace fs = std::filesystem;

namespace {

struct Tally {
  int images = 0;
  int centred = 0;
  [[nodiscard]] double rate() const { return images > 0 ? static_cast<double>(centred) / images : 0.0; }
};

// Every image under `dir`, read as colour (as minder-eval detection --centred-face does).
Tally centred_faces(mc::FaceDetector& det, const fs::path& dir) {
  Tally t;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string ext = e.path().extension().string();
    if (!e.is_regular_file() || (ext != ".pgm" && ext != ".jpg" && ext != ".png")) continue;
    const cv::Mat img = cv::imread(e.path().string(), cv::IMREAD_COLOR);
    if (img.empty()) continue;
    ++t.images;
    const cv::Point2f centre(img.cols / 2.f, img.rows / 2.f);
    const auto found = det.detect(img);
    t.centred += std::any_of(found.begin(), found.end(), [&](const mc::Detection& d) { return d.box.contains(centre); });
  }
  return t;
}

}  // namespace

TEST(FusedOneFacePhotos, FindsTheFaceThatFillsAnAttCrop) {
  MINDER_REQUIRE_SHARED_DATA(dir, "recognition/att_faces");
  auto det = mc::create_face_detector({});
  const Tally t = centred_faces(*det, dir);
  ASSERT_EQ(t.images, 400);
  EXPECT_GE(t.rate(), 0.99);
  mc::DetectorParams without;
  without.fused.direct_scan_pixels = 0;
  auto proposer_only = mc::create_face_detector(without);
  EXPECT_LT(centred_faces(*proposer_only, dir).rate(), 0.99) << "the direct pass is what finds them";
}

TEST(FusedOneFacePhotos, FindsTheCentredFaceInLfwPhotos) {
  MINDER_REQUIRE_SHARED_DATA(dir, "recognition/lfw_open_set/known");
  auto det = mc::create_face_detector({});
  const Tally t = centred_faces(*det, dir);
  ASSERT_EQ(t.images, 1580);
  EXPECT_GE(t.rate(), 0.99);
}
