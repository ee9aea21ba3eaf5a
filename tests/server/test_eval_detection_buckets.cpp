// `minder-eval detection` splits its rates by face size and, given a flags file, by flag value:
// every ground-truth face lands in exactly one size bucket (by box width) and one bucket per
// flag, and a flags file that disagrees with the ground truth is refused with exit 2 and the
// row. Runs the real minder-eval binary on images written here (blank: nothing is found, so the
// face counts are all that is asserted), and on dlib_faces when present (the buckets add up to
// the totals).
#include "support/child_process.hpp"
#include "support/shared_data.hpp"
#include "support/project_binaries.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <opencv2/imgcodecs.hpp>

#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace {

namespace fs = std::filesystem;
using minder::test::ChildProcess;
using nlohmann::json;

using minder::test::kMinderEval;

struct EvalRun {
  int status = -1;
  std::string out, err;
};

EvalRun run_eval(std::vector<std::string> args) {
  std::vector<std::string> argv{kMinderEval, "detection", "--method", "hog"};
  argv.insert(argv.end(), args.begin(), args.end());
  ChildProcess p(argv);
  const auto status = p.wait(std::chrono::seconds(240));
  return {status.value_or(-1), p.out(), p.err()};
}

// A folder with two blank images and boxes of widths 20, 30, 50, 100 and 170 (one per size
// bucket), poses 0,1,0,1,0 and occlusion 2 on the first face only.
class BlankSet : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("minder_buckets_" + std::to_string(::getpid()));
    fs::create_directories(dir_ / "images");
    const cv::Mat blank(240, 320, CV_8UC3, cv::Scalar(90, 120, 150));
    cv::imwrite((dir_ / "images" / "a.png").string(), blank);
    cv::imwrite((dir_ / "images" / "b.png").string(), blank);
    std::ofstream gt(dir_ / "gt_boxes.csv");
    gt << "split,image,x,y,w,h\n"
       << "val,a.png,10,10,20,24\nval,a.png,40,10,30,36\nval,a.png,80,10,50,60\n"
       << "val,b.png,10,10,100,120\nval,b.png,120,10,170,200\n";
  }
  void TearDown() override { fs::remove_all(dir_); }

  void write_flags(const std::string& rows) {
    std::ofstream flags(dir_ / "flags.csv");
    flags << "split,image,face,x,y,w,h,blur,expression,illumination,occlusion,pose,invalid\n" << rows;
  }
  std::vector<std::string> args() const {
    return {"--images", (dir_ / "images").string(), "--gt", (dir_ / "gt_boxes.csv").string()};
  }

  fs::path dir_;
};

TEST_F(BlankSet, EveryFaceLandsInOneSizeBucket) {
  const EvalRun r = run_eval(args());
  ASSERT_EQ(r.status, 0) << r.err;
  const json out = json::parse(r.out);
  ASSERT_EQ(out["by_size"].size(), 5u);
  const std::vector<std::string> labels{"<24", "24-40", "40-80", "80-160", ">=160"};
  for (std::size_t i = 0; i < labels.size(); ++i) {
    EXPECT_EQ(out["by_size"][i]["bucket"], labels[i]);
    EXPECT_EQ(out["by_size"][i]["faces"], 1) << labels[i];
    EXPECT_EQ(out["by_size"][i]["detected"], 0) << labels[i];
  }
  EXPECT_TRUE(out["by_flag"].empty()) << "no flags file: size buckets only";
}

TEST_F(BlankSet, FlagsBesideTheGroundTruthSplitTheFaces) {
  write_flags("val,a.png,0,10,10,20,24,0,0,0,2,0,0\nval,a.png,1,40,10,30,36,0,0,0,0,1,0\n"
              "val,a.png,2,80,10,50,60,0,0,0,0,0,0\nval,b.png,0,10,10,100,120,1,0,0,0,1,0\n"
              "val,b.png,1,120,10,170,200,0,0,0,0,0,0\n");
  const EvalRun r = run_eval(args());
  ASSERT_EQ(r.status, 0) << r.err;
  const json flags = json::parse(r.out)["by_flag"];
  EXPECT_EQ(flags["pose"]["0"]["faces"], 3);
  EXPECT_EQ(flags["pose"]["1"]["faces"], 2);
  EXPECT_EQ(flags["occlusion"]["2"]["faces"], 1);
  EXPECT_EQ(flags["occlusion"]["0"]["faces"], 4);
  EXPECT_EQ(flags["blur"]["1"]["faces"], 1);
}

TEST_F(BlankSet, FlagsThatDisagreeWithTheGroundTruthAreRefused) {
  write_flags("val,a.png,0,10,10,21,30,0,0,0,0,0,0\n");
  const EvalRun r = run_eval(args());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("flags.csv:2"), std::string::npos) << r.err;
  write_flags("val,a.png,7,10,10,20,24,0,0,0,0,0,0\n");
  const EvalRun missing = run_eval(args());
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.err.find("no such face"), std::string::npos) << missing.err;
}

TEST(DetectionBuckets, AddUpToTheTotalsOnRealPhotos) {
  MINDER_REQUIRE_SHARED_DATA(dir, "detection/dlib_faces");
  const EvalRun r = run_eval({"--images", dir.string(), "--gt", (dir / "gt_boxes.csv").string(), "--listed-only"});
  ASSERT_EQ(r.status, 0) << r.err;
  const json out = json::parse(r.out);
  int faces = 0, detected = 0, false_positives = 0;
  for (const json& b : out["by_size"]) {
    faces += b["faces"].get<int>();
    detected += b["detected"].get<int>();
    false_positives += b["false_positives"].get<int>();
  }
  EXPECT_EQ(faces, out["faces"].get<int>());
  EXPECT_EQ(detected, out["detected"].get<int>());
  EXPECT_EQ(false_positives, out["false_positives"].get<int>());
  EXPECT_GT(detected, 0);
}

}  // namespace
