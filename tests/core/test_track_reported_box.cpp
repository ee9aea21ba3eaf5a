// The reported box convention (TrackerParams::face_box) is an output mapping only: the tracker
// follows `follow_box`, so two trackers that differ in face_box alone follow a face along the
// same path, and Track::ellipse is the face ellipse (kJawEllipse) whatever face_box says.
#include <minder/core/track/face_box.hpp>
#include <minder/core/track/tracker.hpp>

#include <opencv2/imgproc.hpp>

#include <gtest/gtest.h>

namespace {

namespace track = minder::core::track;
using minder::core::Detection;
using minder::core::Track;

constexpr double kFps = 30.0;

// A textured disc moving right; the "detector" reports its square box on every third frame,
// so the particle filter follows it alone in between.
cv::Point2f centre_at(int k) { return {80.f + 3.f * static_cast<float>(k), 120.f}; }

cv::Mat render(int k) {
  cv::Mat img(240, 320, CV_8UC1, cv::Scalar(90));
  const cv::Point c(cvRound(centre_at(k).x), cvRound(centre_at(k).y));
  cv::circle(img, c, 24, cv::Scalar(200), cv::FILLED);
  cv::circle(img, c, 10, cv::Scalar(40), 3);
  return img;
}

std::vector<Detection> detections(int k) {
  if (k % 3 != 0) return {};
  const cv::Point2f c = centre_at(k);
  return {{{c.x - 24, c.y - 24, 48, 48}, 0.9f}};
}

std::vector<std::vector<Track>> run(const track::TrackerParams& params, int frames) {
  track::MultiFaceTracker tracker(params);
  std::vector<std::vector<Track>> out;
  for (int k = 0; k < frames; ++k) {
    tracker.update(render(k), k / kFps, detections(k));
    out.push_back(tracker.tracks());
  }
  return out;
}

TEST(ReportedBox, FaceBoxChangesWhatIsReportedNotTheTrajectory) {
  track::TrackerParams head;  // the default head box
  track::TrackerParams tight = head;
  tight.face_box = {0.0, 0.0, 1.0, 1.0};  // the detector's own box
  const auto a = run(head, 30);
  const auto b = run(tight, 30);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    ASSERT_EQ(a[k].size(), b[k].size()) << "frame " << k;
    for (std::size_t i = 0; i < a[k].size(); ++i) {
      const cv::Rect2f mapped = track::convert_box(a[k][i].box, head.face_box, tight.face_box);
      EXPECT_NEAR(mapped.x, b[k][i].box.x, 1e-3) << "frame " << k;
      EXPECT_NEAR(mapped.y, b[k][i].box.y, 1e-3) << "frame " << k;
      EXPECT_NEAR(mapped.width, b[k][i].box.width, 1e-3) << "frame " << k;
      EXPECT_EQ(a[k][i].ellipse.center, b[k][i].ellipse.center) << "frame " << k;
      EXPECT_EQ(a[k][i].ellipse.axes, b[k][i].ellipse.axes) << "frame " << k;
    }
  }
  ASSERT_EQ(a.back().size(), 1u);
  // The head box differs from the detector's box, so the comparison above is not trivial.
  EXPECT_GT(a.back()[0].box.height, b.back()[0].box.height * 1.3f);
}

TEST(ReportedBox, EllipseIsTheFaceEllipseOfTheDetection) {
  const auto tracks = run(track::TrackerParams{}, 1);  // frame 0: the birth, on the detection
  ASSERT_EQ(tracks[0].size(), 1u);
  const cv::Rect2f face = track::face_box_of(detections(0)[0].box, track::kJawEllipse);
  const Track& t = tracks[0][0];
  EXPECT_NEAR(t.ellipse.center.x, face.x + face.width / 2, 1e-3);
  EXPECT_NEAR(t.ellipse.center.y, face.y + face.height / 2, 1e-3);
  EXPECT_NEAR(t.ellipse.axes.width, face.width, 1e-3);
  EXPECT_NEAR(t.ellipse.axes.height, face.height, 1e-3);
  const cv::Rect2f reported = track::face_box_of(detections(0)[0].box, track::TrackerParams{}.face_box);
  EXPECT_NEAR(t.box.x, reported.x, 1e-3);
  EXPECT_NEAR(t.box.height, reported.height, 1e-3);
}

TEST(ReportedBox, SeedTakesAReportedBox) {
  track::MultiFaceTracker tracker(track::TrackerParams{});
  const cv::Rect2f reported = track::face_box_of({56, 96, 48, 48}, tracker.params().face_box);
  tracker.seed(render(0), 0.0, reported);
  ASSERT_EQ(tracker.tracks().size(), 1u);
  EXPECT_NEAR(tracker.tracks()[0].box.x, reported.x, 1e-3);
  EXPECT_NEAR(tracker.tracks()[0].box.width, reported.width, 1e-3);
}

}  // namespace
