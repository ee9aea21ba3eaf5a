// The box conventions (face_box.hpp): the mappings and their inverses, the reported head box
// against the face ellipse, and kJawEllipse re-derived from the dlib_faces jaw landmarks the way
// the header documents (skipped without ../shared/data). The reported box's constants were
// measured on the tracking sequences; test_core_track_regression pins what they give.
#include <minder/core/track/face_box.hpp>
#include <minder/core/track/tracker.hpp>

#include <support/shared_data.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>

namespace {

namespace track = minder::core::track;

void expect_box_near(const cv::Rect2f& actual, const cv::Rect2f& expected, float tolerance) {
  EXPECT_NEAR(actual.x, expected.x, tolerance);
  EXPECT_NEAR(actual.y, expected.y, tolerance);
  EXPECT_NEAR(actual.width, expected.width, tolerance);
  EXPECT_NEAR(actual.height, expected.height, tolerance);
}

TEST(FaceBox, JawEllipseIsAnUprightEllipseBoxTallerThanWide) {
  const cv::Rect2f det{100, 50, 80, 80};
  const cv::Rect2f face = track::face_box_of(det, track::kJawEllipse);
  EXPECT_GT(face.height, face.width * 1.1f);
  EXPECT_NEAR(face.width, 0.916 * 80, 1e-3);
  EXPECT_NEAR(face.height, 1.045 * 80, 1e-3);
  EXPECT_NEAR(face.x + face.width / 2, 140 + 0.027 * 80, 1e-3);
  EXPECT_NEAR(face.y + face.height / 2, 90 + 0.003 * 80, 1e-3);
}

// The reported box is a head box: it holds the face ellipse and reaches above it (forehead,
// hair), and the followed region lies between the two.
TEST(FaceBox, ReportedBoxHoldsTheFaceEllipseAndTheFollowedRegion) {
  const cv::Rect2f det{100, 50, 80, 80};
  const cv::Rect2f face = track::face_box_of(det, track::kJawEllipse);
  const cv::Rect2f reported = track::face_box_of(det, track::TrackerParams{}.face_box);
  const cv::Rect2f followed = track::face_box_of(det, track::TrackerParams{}.follow_box);
  EXPECT_EQ(reported & face, face);
  EXPECT_LT(reported.y, face.y - 0.1f * 80);
  EXPECT_GT(followed.area(), face.area());
  EXPECT_LT(followed.area(), reported.area());
}

TEST(FaceBox, IdentityParamsKeepTheDetectorBox) {
  const cv::Rect2f det{10, 20, 30, 30};
  const cv::Rect2f face = track::face_box_of(det, {0.0, 0.0, 1.0, 1.0});
  expect_box_near(face, det, 1e-4f);
}

TEST(FaceBox, DetectorWidthInvertsTheMapping) {
  const track::FaceBoxParams p{0.1, -0.05, 0.8, 1.3};
  EXPECT_NEAR(track::detector_width_of(track::face_box_of({0, 0, 64, 64}, p), p), 64.0, 1e-3);
}

TEST(FaceBox, DetectorBoxInvertsTheMapping) {
  const track::FaceBoxParams p{0.1, -0.05, 0.8, 1.3};
  const cv::Rect2f det{12, 30, 64, 64};
  const cv::Rect2f back = track::detector_box_of(track::face_box_of(det, p), p);
  expect_box_near(back, det, 1e-3f);
}

TEST(FaceBox, ConvertBoxGoesThroughTheDetectorBox) {
  const track::FaceBoxParams from{0.1, -0.05, 0.8, 1.3};
  const track::FaceBoxParams to{-0.2, 0.1, 1.5, 1.1};
  const cv::Rect2f det{40, 20, 50, 50};
  const cv::Rect2f direct = track::face_box_of(det, to);
  const cv::Rect2f converted = track::convert_box(track::face_box_of(det, from), from, to);
  expect_box_near(converted, direct, 1e-3f);
}

TEST(FaceBox, FaceRegionIsTheEllipsesBox) {
  minder::core::Track t;
  t.box = {0, 0, 200, 200};
  t.ellipse = {{50, 60}, {30, 40}, 0.f};
  const cv::Rect2f r = track::face_region(t);
  EXPECT_FLOAT_EQ(r.x, 35);
  EXPECT_FLOAT_EQ(r.y, 40);
  EXPECT_FLOAT_EQ(r.width, 30);
  EXPECT_FLOAT_EQ(r.height, 40);
}

// Upright ellipse A x^2 + C y^2 + D x + E y = 1 least-squares through the 17 jaw points, in
// units of the face's box (origin at its top-left corner): centre and full axes, or nothing when
// the fit is not an ellipse.
std::optional<cv::Vec4d> jaw_ellipse(const std::vector<cv::Point2d>& jaw) {
  cv::Mat a(static_cast<int>(jaw.size()), 4, CV_64F);
  cv::Mat ones = cv::Mat::ones(static_cast<int>(jaw.size()), 1, CV_64F);
  for (int i = 0; i < a.rows; ++i) {
    const cv::Point2d p = jaw[static_cast<std::size_t>(i)];
    a.at<double>(i, 0) = p.x * p.x;
    a.at<double>(i, 1) = p.y * p.y;
    a.at<double>(i, 2) = p.x;
    a.at<double>(i, 3) = p.y;
  }
  cv::Mat q;
  if (!cv::solve(a, ones, q, cv::DECOMP_SVD)) return std::nullopt;
  const double ca = q.at<double>(0), cc = q.at<double>(1), cd = q.at<double>(2), ce = q.at<double>(3);
  const double cx = -cd / (2 * ca), cy = -ce / (2 * cc);
  const double f = 1 + ca * cx * cx + cc * cy * cy;
  if (f / ca <= 0 || f / cc <= 0) return std::nullopt;
  return cv::Vec4d(cx, cy, 2 * std::sqrt(f / ca), 2 * std::sqrt(f / cc));
}

double upper_median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

TEST(FaceBox, JawEllipseIsTheMedianJawEllipseOfTheDlibFaces) {
  MINDER_REQUIRE_SHARED_DATA(dir, "detection/dlib_faces");
  std::ifstream in(dir / "gt_landmarks68.csv");
  std::string line;
  std::getline(in, line);  // split,image,face_idx,box_x,box_y,box_w,box_h,x0,y0,...
  std::vector<double> cx, cy, w, h;
  while (std::getline(in, line)) {
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream ls(line);
    std::string split, image;
    int idx = 0;
    double bx = 0, by = 0, bw = 0, bh = 0;
    ls >> split >> image >> idx >> bx >> by >> bw >> bh;
    std::vector<cv::Point2d> jaw(17);
    for (auto& p : jaw) {
      ls >> p.x >> p.y;
      p = {(p.x - bx) / bw, (p.y - by) / bw};
    }
    ASSERT_TRUE(ls) << line;
    if (const auto e = jaw_ellipse(jaw)) {
      cx.push_back((*e)[0] - 0.5);
      cy.push_back((*e)[1] - bh / bw / 2);
      w.push_back((*e)[2]);
      h.push_back((*e)[3]);
    }
  }
  ASSERT_GE(cx.size(), 40u);
  const track::FaceBoxParams p = track::kJawEllipse;
  EXPECT_NEAR(upper_median(cx), p.offset_x, 0.005);
  EXPECT_NEAR(upper_median(cy), p.offset_y, 0.005);
  EXPECT_NEAR(upper_median(w), p.width, 0.005);
  EXPECT_NEAR(upper_median(h), p.height, 0.005);
}

}  // namespace
