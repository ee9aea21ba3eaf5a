// Regression on the real photos in ../shared/data/detection/dlib_faces (43 faces in 9 images)
// and the SSD model in ../shared/data/models; skipped when the shared data is absent.
// Thresholds sit a little below what `minder-eval detection` measured (see the README).
#include <minder/core/detect/factory.hpp>
#include <minder/core/detect/grouping.hpp>

#include "support/shared_data.hpp"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <fstream>
#include <map>
#include <sstream>

namespace mc = minder::core;

namespace {

using Truth = std::map<std::string, std::vector<cv::Rect2f>>;

Truth read_truth(const std::filesystem::path& csv) {
  Truth truth;
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::vector<std::string> c;
    for (std::string cell; std::getline(ss, cell, ',');) c.push_back(cell);
    if (c.size() == 6)
      truth[c[1]].emplace_back(std::stof(c[2]), std::stof(c[3]), std::stof(c[4]), std::stof(c[5]));
  }
  return truth;
}

struct Score {
  int faces = 0, detected = 0, false_positives = 0;
};

// Greedy one-to-one matching at IoU >= 0.3, as minder-eval does.
Score score(mc::FaceDetector& det, const std::filesystem::path& dir, const Truth& truth, bool grey) {
  Score s;
  for (const auto& [name, boxes] : truth) {
    cv::Mat img = cv::imread((dir / name).string(), grey ? cv::IMREAD_GRAYSCALE : cv::IMREAD_COLOR);
    EXPECT_FALSE(img.empty()) << name;
    const auto found = det.detect(img);
    std::vector<bool> used(boxes.size());
    int matched = 0;
    for (const auto& d : found) {
      int best = -1;
      float best_iou = 0.3f;
      for (std::size_t i = 0; i < boxes.size(); ++i)
        if (const float v = mc::iou(d.box, boxes[i]); !used[i] && v >= best_iou) best = static_cast<int>(i), best_iou = v;
      if (best >= 0) used[static_cast<std::size_t>(best)] = true, ++matched;
    }
    s.faces += static_cast<int>(boxes.size());
    s.detected += matched;
    s.false_positives += static_cast<int>(found.size()) - matched;
  }
  return s;
}

}  // namespace

TEST(DetectionRegression, FusedMeetsTheTargetOnDlibFaces) {
  MINDER_REQUIRE_SHARED_DATA(dir, "detection/dlib_faces");
  const Truth truth = read_truth(dir / "gt_boxes.csv");
  auto det = mc::create_face_detector({});
  const Score s = score(*det, dir, truth, false);
  EXPECT_EQ(s.faces, 43);
  EXPECT_GE(s.detected, 42);           // detection rate >= 0.97
  EXPECT_LE(s.false_positives, 0);     // error rate <= 0.02 of 43 faces
}

TEST(DetectionRegression, FusedFallsBackOnGreyPhotos) {
  MINDER_REQUIRE_SHARED_DATA(dir, "detection/dlib_faces");
  const Truth truth = read_truth(dir / "gt_boxes.csv");
  auto det = mc::create_face_detector({});
  const Score s = score(*det, dir, truth, true);
  EXPECT_GE(s.detected, 40);
  EXPECT_LE(s.false_positives, 1);
}

TEST(DetectionRegression, HaarDefaultCascadeFindsMostFacesWithFalseOnes) {
  MINDER_REQUIRE_SHARED_DATA(dir, "detection/dlib_faces");
  mc::DetectorParams p;
  p.method = mc::DetectorMethod::haar;
  p.haar.min_size = 24;
  auto det = mc::create_face_detector(p);
  const Score s = score(*det, dir, read_truth(dir / "gt_boxes.csv"), false);
  EXPECT_GE(s.detected, 41);
  EXPECT_GE(s.false_positives, 1);  // what the fused detector's verification is for
}

TEST(DetectionRegression, SsdFindsFacesWhenTheModelIsThere) {
  MINDER_REQUIRE_SHARED_DATA(model_dir, "models/opencv_dnn_ssd_face");
  MINDER_REQUIRE_SHARED_DATA(dir, "detection/dlib_faces");
  mc::DetectorParams p;
  p.method = mc::DetectorMethod::dnn;
  p.dnn.model = (model_dir / "opencv_face_detector_uint8.pb").string();
  auto det = mc::create_face_detector(p);
  EXPECT_EQ(det->name(), "dnn");
  Truth one;
  one["2008_002506.jpg"] = read_truth(dir / "gt_boxes.csv").at("2008_002506.jpg");
  const Score s = score(*det, dir, one, false);
  EXPECT_EQ(s.detected, 3);
  EXPECT_EQ(s.false_positives, 0);
}

// With the SSD configured, the fused detector adds its faces: on dlib_faces it finds at least
// what the SSD finds alone, with no more false positives.
TEST(DetectionRegression, FusedWithTheSsdFindsAtLeastWhatTheSsdFinds) {
  MINDER_REQUIRE_SHARED_DATA(model_dir, "models/opencv_dnn_ssd_face");
  MINDER_REQUIRE_SHARED_DATA(dir, "detection/dlib_faces");
  const Truth truth = read_truth(dir / "gt_boxes.csv");
  mc::DetectorParams p;
  p.dnn.model = (model_dir / "opencv_face_detector_uint8.pb").string();
  auto fused = mc::create_face_detector(p);
  EXPECT_EQ(fused->name(), "fused");
  p.method = mc::DetectorMethod::dnn;
  auto ssd = mc::create_face_detector(p);
  const Score with_ssd = score(*fused, dir, truth, false);
  const Score ssd_alone = score(*ssd, dir, truth, false);
  EXPECT_GE(with_ssd.detected, ssd_alone.detected);
  EXPECT_GE(with_ssd.detected, 42);  // detection rate >= 0.97
  EXPECT_LE(with_ssd.false_positives, ssd_alone.false_positives);
}
