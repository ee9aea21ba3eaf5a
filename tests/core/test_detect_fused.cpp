// The fused detector's speed-ups, checked for what they must not change: proposals found on a
// downscaled copy come back in full-resolution coordinates, region mode confirms only inside
// its regions, the skin-gated search finds what the full scan finds, and the grouping of raw
// proposals keeps neighbouring faces apart. Faces are core/source/drawn_face.hpp's, on clutter.
#include <minder/core/detect/factory.hpp>
#include <minder/core/detect/grouping.hpp>
#include <minder/core/source/drawn_face.hpp>
#include <minder/core/source/frame_source.hpp>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <algorithm>

namespace mc = minder::core;

namespace {

// Faces about `s` pixels wide at `centres`, on a w x h frame of random dark rectangles.
cv::Mat faces_on_clutter(cv::Size size, int s, const std::vector<cv::Point>& centres) {
  cv::Mat img(size, CV_8UC3, cv::Scalar(90, 120, 60));
  cv::RNG rng(5);
  for (int i = 0; i < 80; ++i)
    cv::rectangle(img, cv::Rect(rng.uniform(0, img.cols), rng.uniform(0, img.rows), rng.uniform(5, s / 2),
                                rng.uniform(5, s / 2)),
                  cv::Scalar(rng.uniform(0, 255), rng.uniform(0, 120), rng.uniform(0, 80)), -1);
  for (const cv::Point& c : centres) mc::draw_face(img, c, s);
  return img;
}

bool contains(const mc::Detection& d, cv::Point c) {
  return d.box.contains(cv::Point2f(static_cast<float>(c.x), static_cast<float>(c.y)));
}

mc::DetectorParams fused() { return {}; }

}  // namespace

TEST(Grouping, GroupSimilarKeepsLoneHitsAndNeighbouringFacesApart) {
  const std::vector<cv::Rect> hits{{100, 100, 40, 40}, {102, 101, 40, 40}, {101, 99, 42, 42},
                                   {145, 100, 40, 40}, {146, 101, 40, 40},  // the face next door
                                   {300, 300, 30, 30}};                     // a lone hit
  const auto groups = mc::group_similar(hits, 0.2);
  ASSERT_EQ(groups.size(), 3u);
  EXPECT_NEAR(groups[0].box.x, 101.0, 0.5);
  EXPECT_NEAR(groups[0].box.width, 40.67, 0.1);
  EXPECT_FLOAT_EQ(groups[0].score, 0.75f);  // 3 hits / (3 + 1)
  EXPECT_NEAR(groups[1].box.x, 145.5, 0.5);
  EXPECT_FLOAT_EQ(groups[2].score, 0.5f);
  EXPECT_EQ(groups[2].box, cv::Rect2f(300, 300, 30, 30));
  EXPECT_TRUE(mc::group_similar({}, 0.2).empty());
}

TEST(FusedDetector, DownscaledProposalsMapBackToFullResolution) {
  const std::vector<cv::Point> centres{{200, 200}, {560, 260}};
  const cv::Mat img = faces_on_clutter({800, 480}, 110, centres);
  mc::DetectorParams full = fused(), half = fused();
  half.fused.proposal_scale = 0.5;
  const auto at_full = mc::create_face_detector(full)->detect(img);
  const auto at_half = mc::create_face_detector(half)->detect(img);
  ASSERT_EQ(at_full.size(), 2u);
  ASSERT_EQ(at_half.size(), 2u);
  for (const cv::Point& c : centres) {
    const auto near = [&](const mc::Detection& d) { return contains(d, c); };
    const auto f = std::find_if(at_full.begin(), at_full.end(), near);
    const auto h = std::find_if(at_half.begin(), at_half.end(), near);
    ASSERT_NE(f, at_full.end());
    ASSERT_NE(h, at_half.end()) << "a half-scale proposal mapped to the wrong place";
    // The verifier's box comes from the full-resolution crop either way.
    EXPECT_GT(mc::iou(f->box, h->box), 0.7f);
    EXPECT_NEAR(h->box.width, 110, 35);
  }
}

TEST(FusedDetector, RegionModeConfirmsOnlyInsideItsRegions) {
  const cv::Point face(500, 180);
  const cv::Mat img = faces_on_clutter({720, 400}, 100, {face});
  auto det = mc::create_face_detector(fused());
  const auto whole = det->detect(img);
  ASSERT_EQ(whole.size(), 1u);
  const auto inside = det->detect(img, {cv::Rect(face.x - 110, face.y - 100, 220, 210)});
  ASSERT_EQ(inside.size(), 1u);
  EXPECT_GT(mc::iou(inside[0].box, whole[0].box), 0.8f) << "region boxes are in full-frame coordinates";
  EXPECT_TRUE(det->detect(img, {cv::Rect(0, 0, 300, 300)}).empty());
}

TEST(FusedDetector, SkinGatedSearchFindsWhatTheFullScanFinds) {
  const std::vector<cv::Point> centres{{150, 160}, {480, 300}};
  const cv::Mat img = faces_on_clutter({640, 480}, 90, centres);
  mc::DetectorParams whole = fused(), gated = fused();
  whole.fused.max_search_share = 0.0;  // always the whole frame
  gated.fused.max_search_share = 1.0;  // always only around skin
  const auto a = mc::create_face_detector(whole)->detect(img);
  const auto b = mc::create_face_detector(gated)->detect(img);
  ASSERT_EQ(a.size(), 2u);
  ASSERT_EQ(b.size(), 2u);
  for (const auto& d : b)
    EXPECT_TRUE(std::any_of(a.begin(), a.end(), [&](const mc::Detection& e) { return mc::iou(d.box, e.box) > 0.8f; }));
}

TEST(FusedDetector, AcceptsTheSyntheticSourcesDrawnFaces) {
  mc::SourceSpec spec;  // synthetic 640 x 480, two drawn faces bouncing among boxes
  auto source = mc::open_frame_source(spec);
  auto det = mc::create_face_detector(fused());
  int found = 0, frames = 0;
  for (; frames < 10; ++frames) {
    const auto frame = source->next();
    ASSERT_TRUE(frame.has_value());
    found += static_cast<int>(det->detect(frame->image).size());
  }
  EXPECT_GE(found, 2 * frames - 2);  // both faces in (nearly) every frame
  EXPECT_LE(found, 2 * frames);      // and nothing else
}

TEST(FusedDetector, RefusesBadSpeedParameters) {
  mc::DetectorParams p = fused();
  p.fused.proposal_scale = 0.0;
  EXPECT_THROW((void)mc::create_face_detector(p), std::invalid_argument);
  p.fused.proposal_scale = 1.5;
  EXPECT_THROW((void)mc::create_face_detector(p), std::invalid_argument);
  p = fused();
  p.fused.verify_levels = -1;
  EXPECT_THROW((void)mc::create_face_detector(p), std::invalid_argument);
  p = fused();
  p.fused.max_search_share = 2.0;
  EXPECT_THROW((void)mc::create_face_detector(p), std::invalid_argument);
}
