// `minder-eval load` drives the whole overload mix against the real minderd: WebSocket readers
// (some slow), the REST poller and the enrolment churn all reach the server and are counted, a
// run with nothing wrong reports no error, photos the server refuses stop the run before it
// measures anything, and the memory trend is a least-squares slope. Short runs of the real
// binaries; their fps and memory targets are not asserted here (exit 0 or 3 both print them).
#include "support/child_process.hpp"
#include "support/project_binaries.hpp"

#include <minder/eval/load/trend.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include <unistd.h>

#include <filesystem>

namespace {

using minder::test::ChildProcess;
using nlohmann::json;

using minder::test::kMinderEval;

std::vector<std::string> mix_args(std::vector<std::string> extra) {
  std::vector<std::string> argv{kMinderEval, "load", "--clients", "4", "--slow-share", "0.5", "--slow-ms", "300",
                                "--duration", "6", "--alone", "0.5", "--warmup", "0.2", "--rest-rate", "20",
                                "--uploads-per-s", "2", "--source", "synthetic?width=320&height=240&fps=15",
                                "--config", R"({"recognition":{"normalize":{"align_eyes":false}}})"};
  argv.insert(argv.end(), extra.begin(), extra.end());
  return argv;
}

TEST(EvalLoadMix, EveryShareOfTheMixReachesTheServerWithoutErrors) {
  ChildProcess p(mix_args({}));
  const auto status = p.wait(std::chrono::seconds(180));
  ASSERT_TRUE(status == 0 || status == 3) << (status ? *status : -1) << ": " << p.err();
  const json out = json::parse(p.out(), nullptr, false);
  ASSERT_TRUE(out.is_object()) << p.out();
  EXPECT_EQ(out["slow_clients"], 2);
  EXPECT_EQ(out["errors"], 0) << out["error_kinds"].dump();
  EXPECT_GT(out["messages_per_s"].get<double>(), 0);
  EXPECT_GT(out["rest"]["requests"].get<int>(), 20);  // ~120 due in 6 s
  EXPECT_EQ(out["rest"]["not_2xx"], 0);
  EXPECT_GT(out["enrolment"]["uploads"].get<int>(), 0);
  EXPECT_GT(out["enrolment"]["samples_deleted"].get<int>(), 0);  // every other cycle deletes one
  EXPECT_GT(out["rss_mb_max"].get<double>(), 0);
  EXPECT_GE(out["rss_mb_max"].get<double>(), out["rss_mb_start"].get<double>());
  EXPECT_EQ(out["server_exit"], 0);
  bool all_met = true;
  for (const auto& t : out["targets"]) all_met = all_met && t["met"].get<bool>();
  EXPECT_EQ(out["met"], all_met);
  EXPECT_EQ(*status == 0, all_met);
}

TEST(EvalLoadMix, PhotosWithoutAFaceStopTheRunBeforeItMeasures) {
  const auto dir = std::filesystem::temp_directory_path() / ("minder-load-noface-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  cv::imwrite((dir / "grey.png").string(), cv::Mat(240, 320, CV_8UC3, cv::Scalar(128, 128, 128)));
  ChildProcess p(mix_args({"--photos", dir.string()}));
  const auto status = p.wait(std::chrono::seconds(120));
  std::filesystem::remove_all(dir);
  EXPECT_EQ(status, 1) << p.err();
  EXPECT_NE(p.err().find("accepted none of the photos"), std::string::npos) << p.err();
  EXPECT_TRUE(p.out().empty()) << p.out();
}

TEST(EvalLoadTrend, LeastSquaresSlopeOfASampledSeries) {
  using minder::eval::load::least_squares_slope;
  EXPECT_DOUBLE_EQ(least_squares_slope({}), 0);
  EXPECT_DOUBLE_EQ(least_squares_slope({{1, 5}}), 0);
  EXPECT_DOUBLE_EQ(least_squares_slope({{2, 1}, {2, 9}}), 0);  // one instant: no slope
  EXPECT_NEAR(least_squares_slope({{0, 100}, {1, 100}, {2, 100}}), 0, 1e-12);
  EXPECT_NEAR(least_squares_slope({{0, 10}, {1, 12}, {2, 14}, {3, 16}}), 2, 1e-12);
  // Noise around a rising line: the fit, not the ends.
  EXPECT_NEAR(least_squares_slope({{0, 0}, {1, 3}, {2, 1}, {3, 4}, {4, 2}}), 0.5, 1e-12);
}

}  // namespace
