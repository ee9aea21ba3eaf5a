#include <minder/core/pipeline.hpp>

#include <gtest/gtest.h>

#include <stdexcept>

namespace {

using minder::core::Frame;
using minder::core::FrameResult;

class AddDetection final : public minder::core::Stage {
 public:
  std::string_view name() const override { return "add"; }
  void process(const Frame&, FrameResult& r) override { r.detections.push_back({{1, 2, 3, 4}, 0.5f}); }
};

class Throwing final : public minder::core::Stage {
 public:
  std::string_view name() const override { return "boom"; }
  void process(const Frame&, FrameResult&) override { throw std::runtime_error("bad frame"); }
};

TEST(Pipeline, RunsStagesInOrderAndTimesEach) {
  minder::core::Pipeline p;
  p.add(std::make_unique<AddDetection>());
  p.add(std::make_unique<AddDetection>());
  Frame f{7, 1.5, cv::Mat(24, 32, CV_8UC3, cv::Scalar::all(0))};
  const auto r = p.run(f);
  EXPECT_EQ(r.seq, 7u);
  EXPECT_DOUBLE_EQ(r.t, 1.5);
  EXPECT_EQ(r.width, 32);
  EXPECT_EQ(r.height, 24);
  EXPECT_EQ(r.detections.size(), 2u);
  ASSERT_EQ(r.timings.size(), 2u);
  EXPECT_EQ(r.timings[0].stage, "add");
  EXPECT_TRUE(r.errors.empty());
}

TEST(Pipeline, AFailingStageIsRecordedAndLaterStagesStillRun) {
  minder::core::Pipeline p;
  p.add(std::make_unique<Throwing>());
  p.add(std::make_unique<AddDetection>());
  const auto r = p.run(Frame{1, 0.0, cv::Mat(8, 8, CV_8UC1, cv::Scalar(0))});
  ASSERT_EQ(r.errors.size(), 1u);
  EXPECT_NE(r.errors[0].find("boom: bad frame"), std::string::npos);
  EXPECT_EQ(r.detections.size(), 1u);
}

}  // namespace
