// Detectors on images the test composes: a drawn face (core/source/drawn_face.hpp: bright oval,
// dark eyes and brows, nose, mouth, hair) on random clutter, which every Debian frontal Haar cascade accepts; skin-coloured
// ellipses for the multimodal paper's region analysis; grey copies for the colour fallback.
#include <minder/core/detect/factory.hpp>
#include <minder/core/detect/grouping.hpp>
#include <minder/core/source/drawn_face.hpp>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

namespace mc = minder::core;

namespace {

const std::string kHaarDir = "/usr/share/opencv4/haarcascades/";

// A face about `s` pixels wide, centred in a 4s x 3s frame of clutter. `at` = face centre.
cv::Mat face_on_clutter(int s, cv::Point* at = nullptr) {
  cv::Mat img(s * 3, s * 4, CV_8UC3, cv::Scalar(90, 120, 60));
  cv::RNG rng(7);
  for (int i = 0; i < 60; ++i)
    cv::rectangle(img, cv::Rect(rng.uniform(0, img.cols), rng.uniform(0, img.rows), rng.uniform(5, s / 2),
                                rng.uniform(5, s / 2)),
                  cv::Scalar(rng.uniform(0, 255), rng.uniform(0, 120), rng.uniform(0, 80)), -1);
  const cv::Point c(img.cols / 2, img.rows / 2);
  if (at) *at = c;
  mc::draw_face(img, c, s);
  return img;
}

mc::DetectorParams haar(const std::string& file, mc::HaarGrouping grouping) {
  mc::DetectorParams p;
  p.method = mc::DetectorMethod::haar;
  p.haar.cascade = kHaarDir + file;
  p.haar.grouping = grouping;
  p.haar.min_size = 24;
  return p;
}

bool contains_point(const mc::Detection& d, cv::Point c) {
  return d.box.contains(cv::Point2f(static_cast<float>(c.x), static_cast<float>(c.y)));
}

}  // namespace

TEST(Grouping, ClustersNearbyHitsAndAveragesThem) {
  const std::vector<cv::Rect> hits{{100, 100, 40, 40}, {102, 98, 40, 40}, {98, 102, 44, 44},
                                   {300, 50, 30, 30},  {301, 51, 30, 30}, {302, 52, 30, 30},
                                   {10, 200, 20, 20}};  // a lone hit: below min_hits
  const auto faces = mc::cluster_hits(hits, 0.3, 3);
  ASSERT_EQ(faces.size(), 2u);
  EXPECT_NEAR(faces[0].box.x + faces[0].box.width / 2, 120.67, 0.1);
  EXPECT_NEAR(faces[0].box.width, 41.3, 0.5);
  EXPECT_NEAR(faces[1].box.x, 301.0, 0.5);
  EXPECT_FLOAT_EQ(faces[0].score, 0.5f);  // 3 hits / (3 + 3)
}

TEST(Grouping, OverlappingClustersAtTwoScalesMerge) {
  std::vector<cv::Rect> hits;
  for (int i = 0; i < 3; ++i) hits.emplace_back(100 + i, 100, 40, 40);  // centre 121, 120
  for (int i = 0; i < 3; ++i) hits.emplace_back(90 + i, 90, 64, 64);    // centre 123, 122: too far
  // for the 0.05 distance threshold, so two clusters, whose centres lie inside each other's box.
  const auto faces = mc::cluster_hits(hits, 0.05, 3);
  ASSERT_EQ(faces.size(), 1u);
  EXPECT_NEAR(faces[0].box.width, 52.0, 0.5);
}

TEST(Grouping, SuppressOverlapsKeepsTheBest) {
  const std::vector<mc::Detection> d{{{0, 0, 10, 10}, 0.2f}, {{1, 1, 10, 10}, 0.9f}, {{50, 50, 10, 10}, 0.5f}};
  const auto kept = mc::suppress_overlaps(d, 0.3f);
  ASSERT_EQ(kept.size(), 2u);
  EXPECT_FLOAT_EQ(kept[0].score, 0.9f);
  EXPECT_FLOAT_EQ(kept[1].score, 0.5f);
  EXPECT_FLOAT_EQ(mc::iou({0, 0, 10, 10}, {5, 0, 10, 10}), 50.f / 150.f);
}

TEST(HaarDetector, EveryFrontalCascadeFindsTheComposedFaceUnderBothGroupings) {
  cv::Point centre;
  const cv::Mat img = face_on_clutter(80, &centre);
  for (const char* file : {"haarcascade_frontalface_default.xml", "haarcascade_frontalface_alt.xml",
                           "haarcascade_frontalface_alt2.xml"})
    for (mc::HaarGrouping g : {mc::HaarGrouping::opencv, mc::HaarGrouping::paper}) {
      auto det = mc::create_face_detector(haar(file, g));
      const auto faces = det->detect(img);
      ASSERT_EQ(faces.size(), 1u) << file << " " << mc::to_string(g);
      EXPECT_TRUE(contains_point(faces[0], centre)) << file;
      EXPECT_NEAR(faces[0].box.width, 80, 20) << file;
      EXPECT_GT(faces[0].score, 0.f);
      EXPECT_LT(faces[0].score, 1.f);
      EXPECT_FALSE(faces[0].verified) << file;  // one cascade: a tracker waits for it to recur
    }
}

TEST(HaarDetector, RegionModeSearchesOnlyTheRegionsAndReportsFullFrameBoxes) {
  cv::Point centre;
  const cv::Mat img = face_on_clutter(80, &centre);
  auto det = mc::create_face_detector(haar("haarcascade_frontalface_default.xml", mc::HaarGrouping::opencv));
  const cv::Rect around(centre.x - 70, centre.y - 70, 140, 140);
  const auto inside = det->detect(img, {around, around + cv::Point(10, 5)});  // overlapping: one face
  ASSERT_EQ(inside.size(), 1u);
  EXPECT_TRUE(contains_point(inside[0], centre));
  EXPECT_TRUE(det->detect(img, {cv::Rect(0, 0, 60, 60)}).empty());
  EXPECT_TRUE(det->detect(img, {cv::Rect(-500, -500, 10, 10)}).empty());  // clipped away
}

TEST(FusedDetector, ConfirmsTheComposedFaceInColourAndGrey) {
  cv::Point centre;
  const cv::Mat img = face_on_clutter(100, &centre);
  auto det = mc::create_face_detector({});
  EXPECT_EQ(det->name(), "fused");
  const auto faces = det->detect(img);
  ASSERT_EQ(faces.size(), 1u);
  EXPECT_TRUE(contains_point(faces[0], centre));
  cv::Mat grey;
  cv::cvtColor(img, grey, cv::COLOR_BGR2GRAY);
  const auto grey_faces = det->detect(grey);
  ASSERT_EQ(grey_faces.size(), 1u);
  EXPECT_TRUE(contains_point(grey_faces[0], centre));
}

TEST(FusedDetector, RefusesClutterTheCascadeAloneMightTake) {
  cv::Mat clutter(360, 480, CV_8UC3);
  cv::RNG rng(3);
  rng.fill(clutter, cv::RNG::UNIFORM, 0, 255);
  cv::GaussianBlur(clutter, clutter, cv::Size(0, 0), 2.0);
  auto det = mc::create_face_detector({});
  EXPECT_TRUE(det->detect(clutter).empty());
}

TEST(SkinDetector, FindsSkinEllipseWithFaceRatioAmongClutter) {
  cv::Mat img(240, 320, CV_8UC3, cv::Scalar(160, 110, 40));
  cv::RNG rng(11);
  for (int i = 0; i < 80; ++i)  // blue/green clutter: never skin
    cv::rectangle(img, cv::Rect(rng.uniform(0, 320), rng.uniform(0, 240), rng.uniform(5, 40), rng.uniform(5, 40)),
                  cv::Scalar(rng.uniform(120, 255), rng.uniform(60, 200), rng.uniform(0, 60)), -1);
  const cv::Scalar skin(130, 150, 194);  // ColorChecker light skin, BGR
  cv::ellipse(img, cv::Point(90, 120), cv::Size(28, 40), 0, 0, 360, skin, -1);    // ratio 1.43: a face
  cv::ellipse(img, cv::Point(220, 120), cv::Size(35, 35), 0, 0, 360, skin, -1);   // ratio 1.0: not
  cv::ellipse(img, cv::Point(280, 60), cv::Size(12, 45), 0, 0, 360, skin, -1);    // ratio 3.75: not
  mc::DetectorParams p;
  p.method = mc::DetectorMethod::skin;
  for (mc::SkinRule rule : {mc::SkinRule::ycrcb, mc::SkinRule::uv_linear, mc::SkinRule::uv_nonlinear}) {
    p.skin.rule = rule;
    auto det = mc::create_face_detector(p);
    const auto faces = det->detect(img);
    ASSERT_EQ(faces.size(), 1u) << mc::to_string(rule);
    EXPECT_GT(mc::iou(faces[0].box, cv::Rect2f(62, 80, 56, 80)), 0.8f) << mc::to_string(rule);
    EXPECT_GT(faces[0].score, 0.9f);  // 0.7 x full ellipse + 0.3 x ratio near the middle
  }
  cv::Mat grey;
  cv::cvtColor(img, grey, cv::COLOR_BGR2GRAY);
  p.skin.rule = mc::SkinRule::uv_nonlinear;
  EXPECT_TRUE(mc::create_face_detector(p)->detect(grey).empty());  // no colour, no answer
}

TEST(Factory, RefusesBadMethodParameters) {
  mc::DetectorParams p = haar("no_such_cascade.xml", mc::HaarGrouping::opencv);
  EXPECT_THROW((void)mc::create_face_detector(p), std::invalid_argument);
  p = haar("haarcascade_frontalface_default.xml", mc::HaarGrouping::opencv);
  p.haar.scale_factor = 1.0;
  EXPECT_THROW((void)mc::create_face_detector(p), std::invalid_argument);
  p.method = mc::DetectorMethod::dnn;
  EXPECT_THROW((void)mc::create_face_detector(p), std::invalid_argument);  // no model configured
  p.dnn.model = "/nonexistent/model.pb";
  EXPECT_THROW((void)mc::create_face_detector(p), std::invalid_argument);
  p.method = mc::DetectorMethod::skin;
  p.skin.median_kernel = 4;
  EXPECT_THROW((void)mc::create_face_detector(p), std::invalid_argument);
  auto ok = mc::create_face_detector({});
  EXPECT_THROW((void)ok->detect(cv::Mat()), std::invalid_argument);
}

TEST(Names, MethodsAndGroupingsRoundTrip) {
  for (auto m : {mc::DetectorMethod::haar, mc::DetectorMethod::skin, mc::DetectorMethod::dnn,
                 mc::DetectorMethod::hog, mc::DetectorMethod::fused})
    EXPECT_EQ(mc::detector_method_from_string(mc::to_string(m)), m);
  EXPECT_EQ(mc::haar_grouping_from_string("paper"), mc::HaarGrouping::paper);
  EXPECT_FALSE(mc::detector_method_from_string("viola").has_value());
}
