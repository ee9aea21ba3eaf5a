// Record and replay end to end: the golden recording replays to its expected output, replays are
// byte-identical, a fresh lossless recording by minderd replays to exactly what the live run
// produced, and the executables' replay entry points behave.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <minder/server/record/recording_format.hpp>
#include <minder/server/replay/expect.hpp>
#include <minder/server/replay/replay_session.hpp>

#include "support/child_process.hpp"
#include "support/project_binaries.hpp"

namespace {

namespace fs = std::filesystem;
using minder::test::ChildProcess;
using nlohmann::json;
namespace srv = minder::server;

using minder::test::kMinderd;
using minder::test::kMinderEval;
const fs::path kGolden = fs::path(MINDER_SOURCE_DIR) / "tests/data/replay/synthetic-sim";
const fs::path kGoldenConfig = fs::path(MINDER_SOURCE_DIR) / "tests/data/replay/golden-config.json";

fs::path temp_dir(const std::string& name) {
  auto d = fs::temp_directory_path() / ("minder-replay-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::vector<std::string> replay_lines(const fs::path& dir) {
  std::vector<std::string> lines;
  srv::RecordedMessages out([&](const json& m) { lines.push_back(m.dump()); });
  (void)srv::replay_recording(srv::open_recording(dir), {}, out);
  return lines;
}

std::vector<std::string> file_lines(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

TEST(Replay, GoldenRecordingReplaysToItsExpectedOutput) {
  const auto recording = srv::open_recording(kGolden);
  ASSERT_EQ(recording.frames.size(), 40u);
  EXPECT_EQ(recording.links.size(), 4u);  // ptz, laser, motors, sonar
  std::vector<json> got;
  srv::RecordedMessages out([&](const json& m) { got.push_back(m); });
  const auto summary = srv::replay_recording(recording, {}, out);
  EXPECT_EQ(summary.frames, 40u);
  EXPECT_EQ(summary.device_divergences, 0u);
  const auto report = srv::compare_messages(srv::read_json_lines(kGolden / "expected.jsonl"), got);
  EXPECT_TRUE(report.ok()) << report.to_json().dump(2);
  EXPECT_EQ(report.frames, 40u);

  // The golden exercises what it is meant to: faces tracked, and the control loop driving.
  std::size_t tracked = 0, driving = 0;
  for (const auto& m : got) {
    if (m["type"] == "tracks" && !m["tracks"].empty()) ++tracked;
    if (m["type"] == "control" && m["wheels"]["command"] != "stop") ++driving;
  }
  EXPECT_GT(tracked, 10u);
  EXPECT_GT(driving, 0u);
}

// One replay in-process, one through minder-eval's stdout: the same lines, byte for byte, and the
// same as the golden's expected output.
TEST(Replay, TwoReplaysAreByteIdentical) {
  const auto in_process = replay_lines(kGolden);
  ChildProcess cli({kMinderEval, "replay", kGolden.string()});
  ASSERT_EQ(cli.wait(std::chrono::seconds(120)), 0) << cli.err();
  std::string joined;
  for (const auto& l : in_process) joined += l + "\n";
  ASSERT_FALSE(in_process.empty());
  EXPECT_EQ(cli.out(), joined);
  EXPECT_EQ(in_process, file_lines(kGolden / "expected.jsonl"));
}

TEST(Replay, ALosslessRecordingReplaysToExactlyWhatTheLiveRunProduced) {
  const auto dir = temp_dir("roundtrip");
  ChildProcess p({kMinderd, "--config", kGoldenConfig.string(), "--source", "synthetic?width=320&height=240&seed=5&fps=15",
                  "--listen", "127.0.0.1:0", "--data-dir", (dir / "data").string(), "--log-level", "warn", "--record",
                  (dir / "rec").string(), "--record-format", "png", "--record-frames", "15"});
  const auto status = p.wait(std::chrono::seconds(90));
  ASSERT_TRUE(status) << "minderd did not stop after its 15 frames: " << p.err();
  ASSERT_EQ(*status, 0) << p.err();

  const auto recording = srv::open_recording(dir / "rec");
  EXPECT_TRUE(recording.manifest["complete"].get<bool>());
  EXPECT_EQ(recording.manifest["minder_version"], MINDER_VERSION);
  EXPECT_EQ(recording.config["control"]["follow_nearest"], true);
  ASSERT_EQ(recording.frames.size(), 15u);
  EXPECT_EQ(recording.frames[0].file.extension(), ".png");
  // Every link carries traffic both ways but the motors (the servo controller never answers).
  ASSERT_EQ(recording.links.size(), 4u);
  for (const auto& link : recording.links) {
    bool to = false, from = false;
    for (const auto& c : link.chunks) (c.direction == minder::hw::Direction::to_device ? to : from) = true;
    EXPECT_TRUE(to) << link.device;
    if (link.device != "motors") {
      EXPECT_TRUE(from) << link.device;
    }
  }
  const auto live = file_lines(recording.messages);
  const auto replayed = replay_lines(dir / "rec");
  ASSERT_FALSE(live.empty());
  EXPECT_EQ(replayed, live);
  fs::remove_all(dir);
}

TEST(Replay, EvalExpectSummarisesAMismatchAndFails) {
  // An expectation that is off by more than the tolerance fails with the frame named.
  const auto dir = temp_dir("expect");
  auto expected = srv::read_json_lines(kGolden / "expected.jsonl");
  for (auto& m : expected)
    if (m["type"] == "control" && m["seq"] == 20) m["wheels"]["left"] = m["wheels"]["left"].get<double>() + 0.5;
  {
    std::ofstream out(dir / "off.jsonl");
    for (const auto& m : expected) out << m.dump() << "\n";
  }
  ChildProcess off({kMinderEval, "replay", kGolden.string(), "--expect", (dir / "off.jsonl").string()});
  const auto code = off.wait(std::chrono::seconds(90));
  ASSERT_TRUE(code);
  EXPECT_NE(*code, 0);
  const auto report = json::parse(off.out());
  EXPECT_EQ(report["matched"], 39);
  EXPECT_EQ(report["commands_mismatched"], 1);
  ASSERT_EQ(report["mismatches"].size(), 1u);
  EXPECT_EQ(report["mismatches"][0]["seq"], 20);
  EXPECT_EQ(report["mismatches"][0]["path"], "/wheels/left");
  EXPECT_EQ(report["frames"], 40);
  EXPECT_EQ(report["identity_changes_expected"], report["identity_changes_got"]);
  fs::remove_all(dir);
}

TEST(Replay, MinderdReplaysARecordingAndStopsAtItsEnd) {
  const auto dir = temp_dir("minderd");
  ChildProcess p({kMinderd, "--replay", kGolden.string(), "--replay-speed", "asap", "--listen", "127.0.0.1:0",
                  "--data-dir", dir.string(), "--log-level", "info"});
  const auto status = p.wait(std::chrono::seconds(60));
  ASSERT_TRUE(status) << p.err();
  EXPECT_EQ(*status, 0) << p.err();
  EXPECT_NE(p.err().find("recording:" + kGolden.string()), std::string::npos) << p.err();
  EXPECT_NE(p.err().find("replay finished"), std::string::npos) << p.err();
  fs::remove_all(dir);
}

}  // namespace
