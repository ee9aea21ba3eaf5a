// The golden recording of the simulated robot (tests/data/replay/sim-follow, made by
// scripts/make-golden-recordings.sh): it is what it claims to be — a closed-loop run of
// `--source sim` with lossless frames in which faces are tracked, attention is estimated and the
// wheels are driven, with the household's gallery recorded, whose replay equals what the live run
// produced — and `minder-eval replay` reproduces its expected output byte for
// byte, and passes `--expect` with every frame matched.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include <minder/server/replay/expect.hpp>
#include <minder/server/replay/recording.hpp>

#include "support/child_process.hpp"
#include "support/project_binaries.hpp"

namespace {

namespace fs = std::filesystem;
using minder::test::ChildProcess;
using nlohmann::json;
namespace srv = minder::server;

using minder::test::kMinderEval;
const fs::path kGolden = fs::path(MINDER_SOURCE_DIR) / "tests/data/replay/sim-follow";
constexpr std::size_t kFrames = 60;

std::string file_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(SimGolden, IsALosslessClosedLoopRunOfTheSimulatedRobot) {
  const auto recording = srv::open_recording(kGolden);
  EXPECT_TRUE(recording.manifest["complete"].get<bool>());
  EXPECT_EQ(recording.config["source"]["spec"], "sim");
  EXPECT_EQ(recording.config["control"]["follow_nearest"], true);
  ASSERT_EQ(recording.frames.size(), kFrames);
  EXPECT_EQ(recording.frames.front().file.extension(), ".png");

  std::size_t tracked = 0, attention = 0, driving = 0;
  for (const auto& m : srv::read_json_lines(kGolden / "expected.jsonl")) {
    if (m["type"] == "tracks" && !m["tracks"].empty()) ++tracked;
    if (m["type"] == "attention") ++attention;
    if (m["type"] == "control" && m["wheels"]["command"] != "stop") ++driving;
  }
  EXPECT_GT(tracked, kFrames / 2);
  EXPECT_GT(attention, 0u);
  EXPECT_GT(driving, 0u);
}

// The replay recognises with the recorded gallery: its expected output is the live run's, byte
// for byte, identities included.
TEST(SimGolden, ExpectedOutputIsTheLiveRun) {
  const auto recording = srv::open_recording(kGolden);
  ASSERT_FALSE(recording.gallery.empty());
  bool named = false;
  for (const auto& m : srv::read_json_lines(kGolden / "messages.jsonl"))
    named = named || (m["type"] == "identity" && m["role"] != "stranger");
  EXPECT_TRUE(named) << "nobody of the household was recognised in the live run";
  EXPECT_EQ(file_text(kGolden / "expected.jsonl"), file_text(kGolden / "messages.jsonl"));
}

TEST(SimGolden, ReplaysThroughTheCliByteForByte) {
  ChildProcess cli({kMinderEval, "replay", kGolden.string()});
  ASSERT_EQ(cli.wait(std::chrono::seconds(120)), 0) << cli.err();
  EXPECT_NE(cli.err().find("0 device-view divergences"), std::string::npos) << cli.err();
  EXPECT_EQ(cli.out(), file_text(kGolden / "expected.jsonl"));
}

TEST(SimGolden, PassesExpectWithEveryFrameMatched) {
  ChildProcess cli({kMinderEval, "replay", kGolden.string(), "--expect", (kGolden / "expected.jsonl").string()});
  ASSERT_EQ(cli.wait(std::chrono::seconds(120)), 0) << cli.out() << cli.err();
  const auto report = json::parse(cli.out());
  EXPECT_EQ(report["frames"], kFrames);
  EXPECT_EQ(report["matched"], kFrames);
  EXPECT_TRUE(report["mismatches"].empty()) << report.dump(2);
  EXPECT_EQ(report["commands_mismatched"], 0);
  EXPECT_EQ(report["identity_changes_got"], report["identity_changes_expected"]);
}

}  // namespace
