#include <minder/core/pipeline.hpp>

#include "support/opencv_threads.hpp"

#include <gtest/gtest.h>

#include <opencv2/core/utility.hpp>

#include <chrono>
#include <latch>
#include <stdexcept>
#include <thread>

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

namespace {

// Records how many detections it saw (the earlier steps' output) and throws if told to; with a
// latch, waits (at most 10 s) until every stage of its group has started, which only concurrent
// stages can.
class Marker final : public minder::core::Stage {
 public:
  Marker(std::string name, bool fails, std::latch* started = nullptr)
      : name_(std::move(name)), fails_(fails), started_(started) {}
  std::string_view name() const override { return name_; }
  void process(const Frame&, FrameResult& r) override {
    seen_before = r.detections.size();
    if (started_) {
      started_->count_down();
      const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
      while (!started_->try_wait() && std::chrono::steady_clock::now() < until) std::this_thread::yield();
      met_the_others = started_->try_wait();
    }
    if (fails_) throw std::runtime_error("bad " + name_);
  }
  std::size_t seen_before = 0;
  bool met_the_others = false;

 private:
  std::string name_;
  bool fails_;
  std::latch* started_;
};

using Threads = minder::test::OpenCvThreads;

}  // namespace

TEST(Pipeline, AConcurrentGroupSeesEarlierStepsAndReportsInItsOrder) {
  minder::core::Pipeline p;
  p.add(std::make_unique<AddDetection>());
  auto first = std::make_unique<Marker>("first", false);
  auto second = std::make_unique<Marker>("second", true);
  auto third = std::make_unique<Marker>("third", false);
  Marker *a = first.get(), *c = third.get();
  std::vector<std::unique_ptr<minder::core::Stage>> group;
  group.push_back(std::move(first));
  group.push_back(std::move(second));
  group.push_back(nullptr);
  group.push_back(std::move(third));
  p.add_concurrent(std::move(group));
  p.add(std::make_unique<AddDetection>());
  EXPECT_EQ(p.size(), 5u);
  const Threads two(2);
  const auto r = p.run(Frame{1, 0.0, cv::Mat(8, 8, CV_8UC1, cv::Scalar(0))});
  EXPECT_EQ(a->seen_before, 1u);
  EXPECT_EQ(c->seen_before, 1u);
  ASSERT_EQ(r.timings.size(), 5u);
  const std::vector<std::string> order{"add", "first", "second", "third", "add"};
  for (std::size_t i = 0; i < order.size(); ++i) EXPECT_EQ(r.timings[i].stage, order[i]);
  ASSERT_EQ(r.errors.size(), 1u);
  EXPECT_EQ(r.errors[0], "second: bad second");
  EXPECT_EQ(r.detections.size(), 2u);  // the stage after the group still ran
}

TEST(Pipeline, AConcurrentGroupRunsItsStagesAtOnceOnTwoThreads) {
  std::latch started(2);
  minder::core::Pipeline p;
  auto first = std::make_unique<Marker>("first", false, &started);
  auto second = std::make_unique<Marker>("second", false, &started);
  Marker *a = first.get(), *b = second.get();
  std::vector<std::unique_ptr<minder::core::Stage>> group;
  group.push_back(std::move(first));
  group.push_back(std::move(second));
  p.add_concurrent(std::move(group));
  const Threads two(2);
  const auto r = p.run(Frame{1, 0.0, cv::Mat(8, 8, CV_8UC1, cv::Scalar(0))});
  EXPECT_TRUE(r.errors.empty());
  EXPECT_TRUE(a->met_the_others);
  EXPECT_TRUE(b->met_the_others);
}
