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
}

// A scan window without a hit: no groups, and (under UBSan) no element access into the empty input.
TEST(Grouping, GroupSimilarOfNoHitsIsEmpty) { EXPECT_TRUE(mc::group_similar({}, 0.2).empty()); }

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
    const auto faces = det->detect(frame->image);
    found += static_cast<int>(faces.size());
    // Every face it reports passed the verifier (the tracker confirms such births at once).
    for (const auto& d : faces) EXPECT_TRUE(d.verified);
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
  p = fused();
  p.fused.direct_scan_pixels = -1;
  EXPECT_THROW((void)mc::create_face_detector(p), std::invalid_argument);
  p = fused();
  p.fused.skinless_min_score = p.fused.verify_min_score - 0.1;  // less skin must never mean less proof
  EXPECT_THROW((void)mc::create_face_detector(p), std::invalid_argument);
}

TEST(FusedDetector, SweepSlicesTogetherFindWhatTheFullScanFinds) {
  // A small face (its level is cut into bands) sitting on the middle of the frame, where band
  // borders fall, a middle-sized and a large one.
  const std::vector<cv::Point> centres{{120, 240}, {330, 130}, {500, 330}};
  cv::Mat img = faces_on_clutter({640, 480}, 50, {centres[0]});
  mc::draw_face(img, centres[1], 100);
  mc::draw_face(img, centres[2], 180);
  auto det = mc::create_face_detector(fused());
  const auto whole = det->detect(img);
  ASSERT_EQ(whole.size(), 3u);
  const auto plan = det->plan_sweep(img.size(), 4);
  ASSERT_GT(plan.size(), 1u);
  ASSERT_LE(plan.size(), 4u);
  std::vector<mc::Detection> swept;
  for (const mc::ScanSlice& slice : plan) {
    const auto part = det->detect(img, std::vector<mc::ScanSlice>{slice});
    swept.insert(swept.end(), part.begin(), part.end());
  }
  swept = mc::suppress_overlaps(std::move(swept), 0.5f);
  ASSERT_EQ(swept.size(), 3u);
  for (const auto& d : whole)
    // The same face, though a slice may confirm it through a proposal of another level than
    // the full scan did (so the verifier's box can differ by a level's size).
    EXPECT_TRUE(std::any_of(swept.begin(), swept.end(), [&](const mc::Detection& e) { return mc::iou(d.box, e.box) > 0.5f; }))
        << d.box;
}

TEST(FusedDetector, SweepPlanCoversEverySizeOnceAndTheSmallLevelsInOverlappingBands) {
  auto det = mc::create_face_detector(fused());
  const cv::Size size(640, 480);
  EXPECT_EQ(det->plan_sweep(size, 1).size(), 1u);
  const auto plan = det->plan_sweep(size, 5);
  ASSERT_LE(plan.size(), 5u);
  // Size ranges: disjoint, adjacent, from min_size (32) up to the frame's height.
  std::vector<std::pair<int, int>> ranges;
  for (const auto& s : plan)
    if (std::find(ranges.begin(), ranges.end(), std::pair{s.min_size, s.max_size}) == ranges.end())
      ranges.emplace_back(s.min_size, s.max_size);
  std::sort(ranges.begin(), ranges.end());
  ASSERT_GE(ranges.size(), 2u);
  EXPECT_EQ(ranges.front().first, 32);
  EXPECT_EQ(ranges.back().second, 480);
  for (std::size_t i = 1; i < ranges.size(); ++i) EXPECT_EQ(ranges[i].first, ranges[i - 1].second + 1);
  // Within one range the slices' rows cover the frame, neighbours overlapping by a face.
  for (const auto& [lo, hi] : ranges) {
    std::vector<cv::Rect> rows;
    for (const auto& s : plan)
      if (s.min_size == lo && s.max_size == hi) rows.push_back(s.roi);
    std::sort(rows.begin(), rows.end(), [](const cv::Rect& a, const cv::Rect& b) { return a.y < b.y; });
    EXPECT_EQ(rows.front().y, 0);
    EXPECT_EQ(rows.back().br().y, 480);
    for (std::size_t i = 1; i < rows.size(); ++i) EXPECT_GE(rows[i - 1].br().y - rows[i].y, lo);
    for (const auto& r : rows) EXPECT_EQ(r.width, 640);
  }
}

TEST(FusedDetector, SizeBoundsLimitWhichFacesASliceLooksFor) {
  const cv::Point small(160, 200), large(440, 240);
  cv::Mat img = faces_on_clutter({640, 480}, 60, {small});
  mc::draw_face(img, large, 170);
  auto det = mc::create_face_detector(fused());
  const cv::Rect frame(0, 0, 640, 480);
  ASSERT_EQ(det->detect(img, std::vector<mc::ScanSlice>{{frame}}).size(), 2u);
  const auto big = det->detect(img, std::vector<mc::ScanSlice>{{frame, 120, 260}});
  ASSERT_EQ(big.size(), 1u);
  EXPECT_TRUE(contains(big[0], large));
  const auto little = det->detect(img, std::vector<mc::ScanSlice>{{frame, 32, 90}});
  ASSERT_EQ(little.size(), 1u);
  EXPECT_TRUE(contains(little[0], small));
}
