// Regression of the full tracking stage (particle filter) on the shared MIL sequences with the
// default fused detector: a 100-frame slice of each, and both whole sequences. The whole of
// FaceOcc2 pins the detector-silence bridge: the fused detector finds nothing from about frame
// 340 on (book, hat, turned head), so the frames after it are the particle filter's and its KCF
// bridge's alone. The whole of David pins the reported head box against MIL's loose fixed box.
// Skipped when ../shared/data is absent.
#include <minder/eval/track/metrics.hpp>
#include <minder/core/track/tracking_stage.hpp>

#include <support/shared_data.hpp>

#include <opencv2/imgcodecs.hpp>

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>

namespace {

namespace track = minder::core::track;

std::vector<std::optional<cv::Rect2f>> read_gt(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::vector<std::optional<cv::Rect2f>> out;
  std::string line;
  while (std::getline(in, line)) {
    for (auto& c : line)
      if (c == ',') c = ' ';
    std::istringstream ls(line);
    float x = 0, y = 0, w = 0, h = 0;
    ls >> x >> y >> w >> h;
    out.push_back(w > 0 ? std::optional<cv::Rect2f>({x, y, w, h}) : std::nullopt);
  }
  return out;
}

track::SingleTargetResult run(const std::filesystem::path& dir, const std::string& gt_file, int first, int last,
                              int gt_first) {
  const auto gt = read_gt(dir / gt_file);
  track::TrackingStage stage{track::TrackingStageParams{}};
  track::SingleTargetScore score;
  for (int k = first; k <= last; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "imgs/img%05d.png", k);
    const minder::core::Frame frame{static_cast<std::uint64_t>(k), (k - first) / 30.0,
                                    cv::imread((dir / name).string(), cv::IMREAD_UNCHANGED)};
    EXPECT_FALSE(frame.image.empty()) << name;
    minder::core::FrameResult result;
    stage.process(frame, result);
    const int line = k - gt_first;
    score.add(line >= 0 && line < static_cast<int>(gt.size()) ? gt[static_cast<std::size_t>(line)] : std::nullopt,
              result.tracks);
  }
  return score.result();
}

void expect_at_least(const track::SingleTargetResult& r, double success, double precision) {
  EXPECT_GE(r.success_rate_iou50, success);
  EXPECT_GE(r.precision_20px, precision);
  EXPECT_EQ(r.id_switches, 0);
}

TEST(TrackingRegression, FaceOcc2First100Frames) {
  MINDER_REQUIRE_SHARED_DATA(dir, "tracking/mil_faceocc2");
  const auto r = run(dir, "faceocc2_otb_gt_perframe.txt", 8, 107, 8);
  EXPECT_EQ(r.annotated, 100);
  // Measured 0.98 / 0.96 (0.92 / 0.90 before the fused detector's verified first detection
  // made a confirmed track at once). Haar served this slice while the box was the face ellipse;
  // the head box is placed relative to the fused detector's (dlib's) boxes, and Haar's are
  // looser, so with Haar the box is too big (success 0.07, precision 0.87, 3 switches; README,
  // Tracking).
  expect_at_least(r, 0.96, 0.94);
}

TEST(TrackingRegression, FaceOcc2WholeSequenceThroughDetectorSilence) {
  MINDER_REQUIRE_SHARED_DATA(dir, "tracking/mil_faceocc2");
  const auto r = run(dir, "faceocc2_otb_gt_perframe.txt", 8, 819, 8);
  EXPECT_EQ(r.annotated, 812);
  // Measured 0.951 / 0.995 with the bridge sampling the first silent frame and correcting from
  // 0.05 s (seeds 2 and 3: 0.953 and 0.957; 0.963 / 0.984 with the bridge sampling and
  // correcting from 0.1 s; 0.973 / 0.871 with the face-ellipse box and OpenCV's KCF before;
  // 0.571 / 0.533 without the bridge and face box). The hat (frames 560-640, where OTB's box
  // shrinks while the detector is silent) and the book (400-560, where the bridge trails the
  // visible half of the face) decide it.
  expect_at_least(r, 0.94, 0.98);
}

TEST(TrackingRegression, DavidWholeSequence) {
  MINDER_REQUIRE_SHARED_DATA(dir, "tracking/mil_david");
  const auto r = run(dir, "david_gt.txt", 1, 462, 1);
  EXPECT_EQ(r.annotated, 93);
  // Measured 1.000 / 1.000 (seeds 2 and 3: 1.000 and 0.978; 0.935 / 0.957 before the verified
  // first detection counted and the bridge trailed the turning head by 15-25 px on frames
  // 146-171; 0.226 with the face-ellipse box: MIL's fixed 75x97 box is much looser than the
  // face when David is far away). One frame is 0.011 of this sequence's 93 annotated ones.
  expect_at_least(r, 0.98, 0.98);
}

TEST(TrackingRegression, DavidFirst100Frames) {
  MINDER_REQUIRE_SHARED_DATA(dir, "tracking/mil_david");
  const auto r = run(dir, "david_gt.txt", 1, 100, 1);
  EXPECT_EQ(r.annotated, 20);
  EXPECT_GE(r.success_rate_iou50, 0.95);  // measured 1.0: frame 1 counts (a verified birth)
  EXPECT_GE(r.precision_20px, 0.9);
  EXPECT_EQ(r.id_switches, 0);
}

}  // namespace
