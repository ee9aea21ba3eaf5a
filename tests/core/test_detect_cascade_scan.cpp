// The coarse-to-fine cascade scan's parts, checked against OpenCV itself on a composed image (a
// drawn face, core/source/drawn_face.hpp, on clutter): the window-by-window LBP classifier
// accepts exactly the windows OpenCV accepts, its grid scan is OpenCV's scan of a level, a
// cascade's first stages accept everything the whole cascade accepts, and the coarse-to-fine
// scan finds what OpenCV's dense scan finds.
// Internal parts of minder::core (core/src), reached by path: they have no public header.
#include "../../core/src/detect/cascade_scanner.hpp"
#include "../../core/src/detect/lbp_grid_scan.hpp"
#include "../../core/src/detect/lbp_window_classifier.hpp"

#include <minder/core/detect/factory.hpp>
#include <minder/core/source/drawn_face.hpp>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <set>
#include <tuple>

namespace mc = minder::core;
namespace md = minder::core::detail;

namespace {

const std::string kLbp = "/usr/share/opencv4/lbpcascades/lbpcascade_frontalface.xml";
const std::string kHaar = "/usr/share/opencv4/haarcascades/haarcascade_frontalface_default.xml";

// Grey 8UC1 frame of clutter with drawn faces `side` pixels wide at `centres`.
cv::Mat faces_on_clutter(cv::Size size, int side, const std::vector<cv::Point>& centres) {
  cv::Mat img(size, CV_8UC3, cv::Scalar(90, 120, 60));
  cv::RNG rng(11);
  for (int i = 0; i < 60; ++i)
    cv::rectangle(img, cv::Rect(rng.uniform(0, img.cols), rng.uniform(0, img.rows), rng.uniform(5, 40),
                                rng.uniform(5, 40)),
                  cv::Scalar(rng.uniform(0, 255), rng.uniform(0, 120), rng.uniform(0, 80)), -1);
  for (const cv::Point& c : centres) mc::draw_face(img, c, side);
  cv::Mat grey;
  cv::cvtColor(img, grey, cv::COLOR_BGR2GRAY);
  cv::equalizeHist(grey, grey);
  return grey;
}

using Hit = std::tuple<int, int, int>;  // width, x, y
std::set<Hit> as_set(const std::vector<cv::Rect>& rects) {
  std::set<Hit> out;
  for (const cv::Rect& r : rects) out.emplace(r.width, r.x, r.y);
  return out;
}

// OpenCV's raw hits at the cascade's own window size on `image` (every other pixel).
std::vector<cv::Rect> opencv_hits(cv::CascadeClassifier& cascade, const cv::Mat& image) {
  std::vector<cv::Rect> found;
  const cv::Size w = cascade.getOriginalWindowSize();
  cascade.detectMultiScale(image, found, 1.1, 0, 0, w, w);
  return found;
}

}  // namespace

TEST(LbpWindowClassifier, AcceptsExactlyTheWindowsOpenCvAccepts) {
  const cv::Mat img = faces_on_clutter({160, 120}, 30, {{80, 60}});
  cv::CascadeClassifier cascade(kLbp);
  const md::LbpWindowClassifier classifier(kLbp);
  ASSERT_EQ(classifier.window(), cv::Size(24, 24));
  cv::Mat sum;
  cv::integral(img, sum, CV_32S);
  int accepted = 0, tried = 0;
  // Every corner on its own: OpenCV scanning a window-sized area evaluates that window only.
  for (int y = 0; y + 24 <= img.rows; ++y)
    for (int x = 0; x + 24 <= img.cols; ++x) {
      const bool opencv = !opencv_hits(cascade, img(cv::Rect(x, y, 24, 24))).empty();
      ASSERT_EQ(classifier.accepts(sum, {x, y}), opencv) << "corner " << x << "," << y;
      accepted += opencv ? 1 : 0;
      ++tried;
    }
  EXPECT_GT(accepted, 0);        // the face's windows were among them
  EXPECT_LT(accepted, tried / 10);  // and most of the clutter was refused
}

TEST(LbpWindowClassifier, RefusesCascadesItCannotEvaluate) {
  EXPECT_THROW(md::LbpWindowClassifier{kHaar}, std::invalid_argument);
  EXPECT_THROW(md::LbpWindowClassifier{"/nonexistent.xml"}, std::invalid_argument);
}

std::set<Hit> as_set(const std::vector<cv::Point>& corners, int scale, int width) {
  std::set<Hit> out;
  for (const cv::Point& c : corners) out.emplace(width, c.x * scale, c.y * scale);
  return out;
}

TEST(LbpGridScan, EveryStageOnOpenCvsGridIsOpenCvsScanOfALevel) {
  const cv::Mat img = faces_on_clutter({160, 120}, 30, {{80, 60}});
  cv::CascadeClassifier cascade(kLbp);
  const md::LbpWindowClassifier classifier(kLbp);
  const cv::Size w = classifier.window();
  cv::Mat sum;
  // Scale 1: OpenCV steps 2 pixels (skipping the one after a first-stage failure).
  cv::integral(img, sum, CV_32S);
  const auto at_scale_1 = as_set(opencv_hits(cascade, img));
  ASSERT_FALSE(at_scale_1.empty());
  EXPECT_EQ(as_set(md::grid_hits(classifier.bind(sum), img.size(), w, 2, 0), 1, w.width), at_scale_1);
  // Scale 2 (the same frame doubled): OpenCV steps 1 pixel on the frame resized to half
  // (bit-exact bilinear).
  cv::Mat doubled, level;
  cv::resize(img, doubled, {}, 2.0, 2.0, cv::INTER_LINEAR);
  std::vector<cv::Rect> found;
  cascade.detectMultiScale(doubled, found, 2.0, 0, 0, w * 2, w * 2);
  cv::resize(doubled, level, {img.cols, img.rows}, 0.5, 0.5, cv::INTER_LINEAR_EXACT);
  cv::integral(level, sum, CV_32S);
  ASSERT_FALSE(found.empty());
  EXPECT_EQ(as_set(md::grid_hits(classifier.bind(sum), level.size(), w, 1, 0), 2, 2 * w.width), as_set(found));
}

TEST(LbpGridScan, FirstStagesAcceptEverythingAndRefiningThemFindsTheWholeCascadesWindows) {
  const cv::Mat img = faces_on_clutter({200, 150}, 30, {{100, 75}});
  const md::LbpWindowClassifier classifier(kLbp);
  ASSERT_EQ(classifier.stage_count(), 20);
  const cv::Size w = classifier.window();
  cv::Mat sum;
  cv::integral(img, sum, CV_32S);
  const auto cascade = classifier.bind(sum);
  const auto full = md::grid_hits(cascade, img.size(), w, 2, 0);
  const auto first3 = md::grid_hits(cascade, img.size(), w, 2, 3);
  ASSERT_FALSE(full.empty());
  const auto f = as_set(full, 1, 24), c = as_set(first3, 1, 24);
  EXPECT_TRUE(std::includes(c.begin(), c.end(), f.begin(), f.end()));
  EXPECT_GT(c.size(), f.size());
  EXPECT_EQ(as_set(md::grid_hits(cascade, img.size(), w, 2, 20), 1, 24), f);  // every stage = 0
  // Radius 0 on the same grid: the whole cascade on exactly the coarse corners.
  EXPECT_EQ(as_set(md::refine_hits(cascade, img.size(), w, first3, 0, 2), 1, 24), f);
  // Radius 2 on every pixel: those and more, each corner once, all accepted by the whole cascade.
  const auto refined = md::refine_hits(cascade, img.size(), w, first3, 2, 1);
  const auto r = as_set(refined, 1, 24);
  EXPECT_EQ(r.size(), refined.size());
  EXPECT_TRUE(std::includes(r.begin(), r.end(), f.begin(), f.end()));
  EXPECT_GT(r.size(), f.size());
  for (const cv::Point& p : refined) EXPECT_EQ(cascade.stages_passed(p), 20);
  EXPECT_TRUE(md::refine_hits(cascade, img.size(), w, {}, 2, 1).empty());
}

TEST(CascadeScanner, CoarseToFineKeepsOpenCvsSmallLevelsAndFindsTheLargeFaces) {
  // A small face (levels of scale < 2, scanned as OpenCV scans them) and a large one (scale
  // >= 2, coarse-to-fine).
  const cv::Mat img = faces_on_clutter({480, 320}, 36, {{90, 90}});
  cv::Mat frame = img.clone();
  {
    cv::Mat colour;
    cv::cvtColor(frame, colour, cv::COLOR_GRAY2BGR);
    mc::draw_face(colour, {330, 180}, 120);
    cv::cvtColor(colour, frame, cv::COLOR_BGR2GRAY);
  }
  md::CascadeScanner dense(kLbp), coarse_fine(kLbp, 3);
  const md::ScanParams p{mc::HaarGrouping::opencv, 1.25, 0, 0.0, 32, 0, false};
  const auto a = dense.raw_hits(frame, p), b = coarse_fine.raw_hits(frame, p);
  // Below scale 2 (windows < 48 px) the two scans are the same scan.
  const auto small = [](const std::vector<cv::Rect>& hits) {
    std::vector<cv::Rect> out;
    std::copy_if(hits.begin(), hits.end(), std::back_inserter(out), [](const cv::Rect& r) { return r.width < 48; });
    return as_set(out);
  };
  ASSERT_FALSE(small(a).empty());
  EXPECT_EQ(small(b), small(a));
  // Above it, the large face is found.
  const cv::Rect large_face(330 - 60, 180 - 60, 120, 120);
  const auto on_large = [&](const std::vector<cv::Rect>& hits) {
    return std::count_if(hits.begin(), hits.end(), [&](const cv::Rect& r) {
      return r.width >= 48 && (r & large_face).area() > r.area() / 2;
    });
  };
  ASSERT_GT(on_large(a), 0);
  EXPECT_GT(on_large(b), 0);
  EXPECT_THROW(md::CascadeScanner(kHaar, 3), std::invalid_argument);  // needs an LBP cascade
  EXPECT_THROW(md::CascadeScanner(kLbp, 21), std::invalid_argument);
}

TEST(CascadeScanner, SmallLevelsCoarseToFineStillFindTheSmallFace) {
  // Lossy by design (a face OpenCV accepts at one corner may have no coarse corner near it that
  // passes the coarse stages: a second face drawn at (330, 200) here is lost), so one face.
  const cv::Mat frame = faces_on_clutter({480, 320}, 36, {{90, 90}});
  md::CascadeScanner dense(kLbp), small_too(kLbp, 3, 4);
  const md::ScanParams p{mc::HaarGrouping::opencv, 1.25, 0, 0.0, 32, 47, false};  // levels below scale 2 only
  const auto a = dense.raw_hits(frame, p), b = small_too.raw_hits(frame, p);
  for (const cv::Point& c : {cv::Point(90, 90)}) {
    const auto on_face = [&](const std::vector<cv::Rect>& hits) {
      return std::count_if(hits.begin(), hits.end(), [&](const cv::Rect& r) { return r.contains(c); });
    };
    ASSERT_GT(on_face(a), 0);
    EXPECT_GT(on_face(b), 0) << "face at " << c;
  }
  // Every window it reports lies on OpenCV's grid of its level (even corners of that level).
  ASSERT_FALSE(b.empty());
  for (const cv::Rect& r : b) {
    const double scale = std::pow(1.25, std::round(std::log(r.width / 24.0) / std::log(1.25)));
    EXPECT_EQ(cvRound(r.x / scale) % 2, 0);
    EXPECT_EQ(cvRound(r.y / scale) % 2, 0);
  }
  EXPECT_LE(b.size(), a.size() + 4);  // a few windows OpenCV skipped may come in addition
  EXPECT_THROW(md::CascadeScanner(kLbp, 0, 21), std::invalid_argument);
  EXPECT_THROW(md::CascadeScanner(kLbp, 0, -1), std::invalid_argument);
}

TEST(FusedDetector, CoarseToFineProposalsConfirmTheComposedFaces) {
  cv::Mat img(360, 480, CV_8UC3, cv::Scalar(90, 120, 60));
  mc::draw_face(img, {120, 150}, 60);
  mc::draw_face(img, {340, 170}, 130);
  mc::DetectorParams p;
  p.fused.coarse_stages = 3;
  auto det = mc::create_face_detector(p);
  cv::Mat grey;
  cv::cvtColor(img, grey, cv::COLOR_BGR2GRAY);
  for (const cv::Mat& frame : {img, grey}) {
    const auto found = det->detect(frame);
    EXPECT_EQ(found.size(), 2u);
    for (cv::Point c : {cv::Point(120, 150), cv::Point(340, 170)})
      EXPECT_TRUE(std::any_of(found.begin(), found.end(), [&](const mc::Detection& d) {
        return d.box.contains(cv::Point2f(static_cast<float>(c.x), static_cast<float>(c.y)));
      }));
  }
  p.fused.coarse_stages = -1;
  EXPECT_THROW((void)mc::create_face_detector(p), std::invalid_argument);
}
