// Replay reproduces the robot: a session of the simulated robot recorded by the real minderd
// (`--source sim --record`, the default config: the robot follows the master it recognises)
// replays to every recorded tracks, identity, attention and control message, byte for byte, and
// passes `minder-eval replay --expect`. Each input the recording holds for that is needed: with
// the gallery snapshots stripped the identities differ, with the device views stripped the
// control messages do. On the sim-follow golden: a version 1 recording (no gallery) is still read
// and replays with nobody enrolled; a missing gallery index or model file is an error naming it.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include <minder/server/replay/expect.hpp>
#include <minder/server/replay/recording.hpp>

#include "support/child_process.hpp"
#include "support/project_binaries.hpp"
#include "support/sim_recording.hpp"

namespace {

namespace fs = std::filesystem;
using minder::test::ChildProcess;
using nlohmann::json;
namespace srv = minder::server;

using minder::test::kMinderEval;
constexpr int kFrames = 120;  // 6 s at 20 fps: the master is recognised and followed

std::string file_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

struct Replayed {
  int status = -1;
  json report;  // with --expect
  std::string out, err;
};

Replayed replay(const fs::path& dir, bool expect) {
  std::vector<std::string> argv{kMinderEval, "replay", dir.string()};
  if (expect) argv.insert(argv.end(), {"--expect", (dir / "messages.jsonl").string()});
  ChildProcess cli(argv);
  Replayed r;
  r.status = cli.wait(std::chrono::seconds(180)).value_or(-1);
  r.out = cli.out();
  r.err = cli.err();
  if (expect && r.status != -1 && !r.out.empty()) r.report = json::parse(r.out);
  return r;
}

// A copy of `recording` in `root`/`name`, to strip an input from.
fs::path copy_of(const fs::path& recording, const fs::path& root, const std::string& name) {
  const fs::path dir = root / name;
  fs::remove_all(dir);
  fs::copy(recording, dir, fs::copy_options::recursive);
  return dir;
}

// True when some mismatch is on a message of `type` and its path contains `part`.
bool mismatch_on(const json& report, const std::string& type, const std::string& part = "") {
  for (const auto& m : report["mismatches"])
    if (m["type"] == type && m["path"].get<std::string>().find(part) != std::string::npos) return true;
  return false;
}

void strip_gallery(const fs::path& dir) { std::ofstream(dir / "gallery.jsonl", std::ios::trunc).flush(); }

void strip_device_views(const fs::path& dir) {
  std::string lines;
  {
    std::ifstream in(dir / "frames.jsonl");
    for (std::string text; std::getline(in, text);) {
      json line = json::parse(text);
      line["devices"] = nullptr;
      lines += line.dump() + '\n';
    }
  }
  std::ofstream(dir / "frames.jsonl", std::ios::trunc) << lines;
}

// The --expect report of a copy of `recorded` with `strip` applied; its replay must fail (exit 3).
json failing_report(const fs::path& recorded, const fs::path& root, const std::string& name, void (*strip)(const fs::path&)) {
  const auto dir = copy_of(recorded, root, name);
  strip(dir);
  const auto r = replay(dir, true);
  EXPECT_EQ(r.status, 3) << r.out << r.err;
  return r.report.is_null() ? json::object({{"mismatches", json::array()}, {"matched", kFrames}}) : r.report;
}

struct TempDir {
  TempDir() : path(fs::temp_directory_path() / ("minder-replay-robot-" + std::to_string(::getpid()))) {
    fs::remove_all(path);
    fs::create_directories(path / "data");
  }
  ~TempDir() { fs::remove_all(path); }
  fs::path path;
};

// One test, because the live session (the household enrolled and trained, then 120 frames) is
// the slow part and each test runs in a process of its own.
TEST(ReplayRobot, ALiveSimSessionReplaysExactlyAndOnlyWithItsGalleryAndDeviceViews) {
  TempDir root;
  const fs::path recorded = root.path / "session";
  ASSERT_NO_FATAL_FAILURE(minder::test::record_sim_session(recorded, root.path / "data", kFrames));

  // What the live run did, so the replay has something to reproduce: the master named, the
  // robot following a track with the wheels.
  const auto recording = srv::open_recording(recorded);
  ASSERT_EQ(recording.frames.size(), static_cast<std::size_t>(kFrames));
  ASSERT_FALSE(recording.gallery.empty());
  EXPECT_EQ(recording.gallery.front().from_seq, recording.frames.front().seq);
  bool master_named = false, driven_at_a_track = false;
  for (const auto& m : srv::read_json_lines(recorded / "messages.jsonl")) {
    master_named = master_named || (m["type"] == "identity" && m["role"] == "master");
    driven_at_a_track =
        driven_at_a_track || (m["type"] == "control" && !m["target_track"].is_null() && m["wheels"]["command"] != "stop");
  }
  EXPECT_TRUE(master_named);
  EXPECT_TRUE(driven_at_a_track);

  {
    SCOPED_TRACE("the replay prints the live messages byte for byte");
    const auto r = replay(recorded, false);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.err.find("0 device-view divergences"), std::string::npos) << r.err;
    EXPECT_EQ(r.out, file_text(recorded / "messages.jsonl"));
  }
  {
    SCOPED_TRACE("--expect matches every frame");
    const auto r = replay(recorded, true);
    ASSERT_EQ(r.status, 0) << r.out << r.err;
    EXPECT_EQ(r.report["frames"], kFrames);
    EXPECT_EQ(r.report["matched"], kFrames);
    EXPECT_EQ(r.report["commands_mismatched"], 0);
    EXPECT_GT(r.report["identity_changes_expected"].get<int>(), 0);
    EXPECT_EQ(r.report["identity_changes_got"], r.report["identity_changes_expected"]);
  }
  {
    SCOPED_TRACE("without the gallery snapshots the identities differ");
    const json report = failing_report(recorded, root.path, "no-gallery", strip_gallery);
    EXPECT_LT(report["matched"].get<int>(), kFrames);
    EXPECT_TRUE(mismatch_on(report, "tracks", "identity") || mismatch_on(report, "identity")) << report.dump(2);
    EXPECT_NE(report["identity_changes_got"], report["identity_changes_expected"]);
  }
  {
    SCOPED_TRACE("without the device views the control messages differ");
    const json report = failing_report(recorded, root.path, "no-devices", strip_device_views);
    EXPECT_TRUE(mismatch_on(report, "control")) << report.dump(2);
    EXPECT_GT(report["commands_mismatched"].get<int>(), 0);
  }
}

const fs::path kGolden = fs::path(MINDER_SOURCE_DIR) / "tests/data/replay/sim-follow";

TEST(ReplayRobot, AVersionOneRecordingReplaysWithNobodyEnrolled) {
  TempDir root;
  const auto dir = copy_of(kGolden, root.path, "version-1");
  json manifest = json::parse(file_text(dir / "manifest.json"));
  manifest["format_version"] = 1;
  manifest.erase("gallery");
  std::ofstream(dir / "manifest.json", std::ios::trunc) << manifest.dump(2);
  const auto recording = srv::open_recording(dir);
  EXPECT_TRUE(recording.gallery.empty());
  const auto r = replay(dir, true);
  ASSERT_EQ(r.status, 3) << r.out << r.err;  // the live run had the household enrolled
  EXPECT_GT(r.report["identity_changes_expected"].get<int>(), 0);
  EXPECT_TRUE(mismatch_on(r.report, "tracks", "identity") || mismatch_on(r.report, "identity")) << r.report.dump(2);
}

TEST(ReplayRobot, AVersionTwoRecordingWithoutItsGalleryIndexIsAnError) {
  TempDir root;
  const auto dir = copy_of(kGolden, root.path, "no-gallery-index");
  fs::remove(dir / "gallery.jsonl");
  try {
    (void)srv::open_recording(dir);
    FAIL() << "opened a recording without its gallery index";
  } catch (const minder::hw::RecordingError& e) {
    EXPECT_EQ(e.file(), dir / "gallery.jsonl") << e.what();
  }
}

TEST(ReplayRobot, AMissingGalleryModelFileNamesTheGalleryLine) {
  TempDir root;
  const auto dir = copy_of(kGolden, root.path, "no-model-file");
  const auto recording = srv::open_recording(dir);
  fs::path model;
  for (const auto& s : recording.gallery)
    if (s.model_file) model = *s.model_file;
  ASSERT_FALSE(model.empty()) << "the live run trained no recogniser";
  fs::remove(model);
  try {
    (void)srv::open_recording(dir);
    FAIL() << "opened a recording without its gallery model";
  } catch (const minder::hw::RecordingError& e) {
    EXPECT_EQ(e.file(), dir / "gallery.jsonl") << e.what();
    EXPECT_NE(std::string(e.what()).find("is missing"), std::string::npos) << e.what();
  }
}

}  // namespace
