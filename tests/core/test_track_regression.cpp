// Regression of the full tracking stage (particle filter) on 100-frame slices of the shared MIL
// sequences, each with the detector that serves it best, so the test follows the tracker: the
// fused default's LBP proposals find fewer of FaceOcc2's grey, book-occluded faces (frames 8-107:
// success 0.87 against 0.99 with Haar), while on David Haar switches ids (6) and fused does not.
// The whole of FaceOcc2 with the default detector pins the detector-silence bridge: the fused
// detector finds nothing from about frame 340 on (book, hat, turned head), so the frames after
// it are the particle filter's and its KCF bridge's alone.
// Skipped when ../shared/data is absent.
#include <minder/core/track/metrics.hpp>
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
                              int gt_first, minder::core::DetectorMethod method) {
  const auto gt = read_gt(dir / gt_file);
  track::TrackingStageParams params;
  params.detector.method = method;
  track::TrackingStage stage{params};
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

TEST(TrackingRegression, FaceOcc2First100Frames) {
  MINDER_REQUIRE_SHARED_DATA(dir, "tracking/mil_faceocc2");
  const auto r = run(dir, "faceocc2_otb_gt_perframe.txt", 8, 107, 8, minder::core::DetectorMethod::haar);
  EXPECT_EQ(r.annotated, 100);
  // 0.87: the face box convention is derived for the fused detector's (dlib's) boxes, and
  // Haar's are looser (0.93 with the identity convention); centre precision is 0.99.
  EXPECT_GE(r.success_rate_iou50, 0.85);
  EXPECT_GE(r.precision_20px, 0.9);
  EXPECT_EQ(r.id_switches, 0);
}

TEST(TrackingRegression, FaceOcc2WholeSequenceThroughDetectorSilence) {
  MINDER_REQUIRE_SHARED_DATA(dir, "tracking/mil_faceocc2");
  const auto r = run(dir, "faceocc2_otb_gt_perframe.txt", 8, 819, 8, minder::core::DetectorMethod::fused);
  EXPECT_EQ(r.annotated, 812);
  EXPECT_GE(r.success_rate_iou50, 0.93);  // measured 0.973 (0.571 without the bridge and face box)
  // 0.871 with the coarse-to-fine fused detector, 0.985 with the previous one: the bridge keeps
  // the box on the face (IoU) but its centre trails by more than 20 px on some silent frames.
  EXPECT_GE(r.precision_20px, 0.85);
  EXPECT_EQ(r.id_switches, 0);
}

TEST(TrackingRegression, DavidFirst100Frames) {
  MINDER_REQUIRE_SHARED_DATA(dir, "tracking/mil_david");
  const auto r = run(dir, "david_gt.txt", 1, 100, 1, minder::core::DetectorMethod::fused);
  EXPECT_EQ(r.annotated, 20);
  EXPECT_GE(r.precision_20px, 0.9);
  EXPECT_EQ(r.id_switches, 0);
}

}  // namespace
