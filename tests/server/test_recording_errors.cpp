// Corrupt and truncated recordings: each gets an error naming the file and the byte offset, and
// minder-eval replay exits non-zero with it.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <minder/hardware/record/link_log.hpp>
#include <minder/server/replay/expect.hpp>
#include <minder/server/replay/recording.hpp>

#include "support/child_process.hpp"
#include "support/project_binaries.hpp"

namespace {

namespace fs = std::filesystem;
using minder::hw::RecordingError;
using minder::server::open_recording;

const fs::path kGolden = fs::path(MINDER_SOURCE_DIR) / "tests/data/replay/synthetic-sim";

struct Copy {
  explicit Copy(const std::string& name)
      : dir(fs::temp_directory_path() / ("minder-corrupt-" + name + "-" + std::to_string(::getpid()))) {
    fs::remove_all(dir);
    fs::copy(kGolden, dir, fs::copy_options::recursive);
  }
  ~Copy() { fs::remove_all(dir); }
  fs::path dir;
};

// The error open_recording (and loading every frame) throws, or a test failure.
RecordingError error_of(const fs::path& dir) {
  try {
    const auto r = open_recording(dir);
    for (const auto& f : r.frames) (void)minder::server::load_frame(f);
  } catch (const RecordingError& e) {
    return e;
  }
  ADD_FAILURE() << "the recording read without an error";
  return RecordingError(dir, 0, "none");
}

TEST(RecordingErrors, ATruncatedLinkLogNamesTheLogAndTheTornRecord) {
  Copy c("link");
  const auto log = c.dir / "links/laser.mlink";
  const auto size = fs::file_size(log);
  fs::resize_file(log, size - 5);
  const auto e = error_of(c.dir);
  EXPECT_EQ(e.file(), log);
  EXPECT_LT(e.offset(), size - 5);
  EXPECT_GT(e.offset(), 0u);
  EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
}

TEST(RecordingErrors, ATruncatedFrameIndexNamesTheLineOffset) {
  Copy c("index");
  const auto index = c.dir / "frames.jsonl";
  std::string text;
  {
    std::ifstream in(index);
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  const auto last_line = text.rfind('\n', text.size() - 2) + 1;
  fs::resize_file(index, text.size() - 10);
  const auto e = error_of(c.dir);
  EXPECT_EQ(e.file(), index);
  EXPECT_EQ(e.offset(), last_line);
}

TEST(RecordingErrors, ACutFrameImageIsNamed) {
  Copy c("frame");
  const auto frame = c.dir / "frames/000017.jpg";
  fs::resize_file(frame, fs::file_size(frame) / 2);
  const auto e = error_of(c.dir);
  EXPECT_EQ(e.file(), frame);
  EXPECT_EQ(e.offset(), fs::file_size(frame));
}

TEST(RecordingErrors, AMissingFrameAndABadManifestAreNamed) {
  Copy c("manifest");
  fs::remove(c.dir / "frames/000003.jpg");
  auto e = error_of(c.dir);
  EXPECT_EQ(e.file(), c.dir / "frames.jsonl");
  EXPECT_NE(std::string(e.what()).find("000003.jpg"), std::string::npos) << e.what();

  std::ofstream(c.dir / "manifest.json") << "{\"format\": \"minder-recording\", \"format_version\": 1,";
  e = error_of(c.dir);
  EXPECT_EQ(e.file(), c.dir / "manifest.json");
  std::ofstream(c.dir / "manifest.json") << R"({"format": "minder-recording", "format_version": 99, "config": {}, "links": []})";
  e = error_of(c.dir);
  EXPECT_NE(std::string(e.what()).find("format_version 99"), std::string::npos) << e.what();
}

// Every manifest the reader cannot take is a RecordingError naming the manifest: a key of the
// wrong type or missing, a number beyond a double, an index or messages file outside the recording.
TEST(RecordingErrors, AManifestOfTheWrongShapeIsNamed) {
  Copy c("shape");
  std::string original;
  {
    std::ifstream in(c.dir / "manifest.json");
    original.assign(std::istreambuf_iterator<char>(in), {});
  }
  const auto with = [&](const std::string& key_and_value) {
    // The golden manifest is one object: the key goes in last, overriding the one it names.
    std::ofstream(c.dir / "manifest.json") << original.substr(0, original.rfind('}')) << "," << key_and_value << "}";
    return error_of(c.dir);
  };
  for (const std::string bad : {R"("frames": 3)", R"("frames": {"index": 7})", R"("complete": "yes")",
                                R"("frame_count": -1)", R"("messages": ["x"])", R"("minder_version": 1e309)",
                                R"("frames": {"index": "../frames.jsonl"})", R"("messages": "/etc/passwd")",
                                R"("format": 3)", R"("format_version": "1")"}) {
    const auto e = with(bad);
    EXPECT_EQ(e.file(), c.dir / "manifest.json") << bad << ": " << e.what();
  }
}

TEST(RecordingErrors, AMessageLineWithANumberBeyondADoubleIsNamed) {
  Copy c("messages");
  const auto file = c.dir / "messages.jsonl";
  std::ofstream(file) << R"({"seq": 1, "type": "tracks", "t": 0})" << "\n" << R"({"seq": 2, "type": "tracks", "t": 1e309})" << "\n";
  try {
    (void)minder::server::read_json_lines(file);
    ADD_FAILURE() << "the file was read";
  } catch (const RecordingError& e) {
    EXPECT_EQ(e.file(), file);
    EXPECT_EQ(e.offset(), 37u);  // the second line
  }
}

TEST(RecordingErrors, MinderEvalReportsTheFileAndOffsetAndFails) {
  Copy c("eval");
  const auto log = c.dir / "links/ptz.mlink";
  fs::resize_file(log, fs::file_size(log) - 1);
  minder::test::ChildProcess p({minder::test::kMinderEval, "replay", c.dir.string()});
  const auto status = p.wait(std::chrono::seconds(30));
  ASSERT_TRUE(status);
  EXPECT_EQ(*status, 1);
  EXPECT_TRUE(p.out().empty()) << p.out();
  EXPECT_NE(p.err().find(log.string() + " at byte "), std::string::npos) << p.err();
}

}  // namespace
