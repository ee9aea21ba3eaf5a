// A recording whose recorder was killed (its manifest never said "complete") reads up to its last
// complete frame: a cut last index line, a cut last frame image and a torn last link record are
// left out. The same cuts in a complete recording stay errors (test_recording_errors.cpp), and a
// cut recording with a fault in its middle is still refused.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <minder/hardware/record/link_log.hpp>
#include <minder/server/replay/recording.hpp>

namespace {

namespace fs = std::filesystem;
using minder::hw::RecordingError;
using minder::server::open_recording;
using nlohmann::json;

const fs::path kGolden = fs::path(MINDER_SOURCE_DIR) / "tests/data/replay/synthetic-sim";

// A copy of the golden recording as a killed recorder leaves it: "complete" false.
struct CutCopy {
  explicit CutCopy(const std::string& name)
      : dir(fs::temp_directory_path() / ("minder-cut-" + name + "-" + std::to_string(::getpid()))) {
    fs::remove_all(dir);
    fs::copy(kGolden, dir, fs::copy_options::recursive);
    std::ifstream in(dir / "manifest.json");
    json m = json::parse(in);
    frames = m["frame_count"].get<std::size_t>();
    m["complete"] = false;
    m["frame_count"] = 0;  // a killed recorder never wrote the final count
    std::ofstream(dir / "manifest.json") << m.dump(2);
  }
  ~CutCopy() { fs::remove_all(dir); }
  fs::path dir;
  std::size_t frames = 0;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

TEST(RecordingCut, AnUncutIncompleteRecordingReadsEveryFrame) {
  CutCopy c("whole");
  const auto r = open_recording(c.dir);
  EXPECT_EQ(r.frames.size(), c.frames);
  ASSERT_GT(c.frames, 3u);
}

TEST(RecordingCut, ACutIndexLineIsLeftOut) {
  CutCopy c("index");
  const auto index = c.dir / "frames.jsonl";
  fs::resize_file(index, fs::file_size(index) - 10);
  const auto r = open_recording(c.dir);
  ASSERT_EQ(r.frames.size(), c.frames - 1);
  for (const auto& f : r.frames) EXPECT_FALSE(minder::server::load_frame(f).empty());
}

TEST(RecordingCut, ACutLastFrameImageIsLeftOut) {
  CutCopy c("image");
  const auto r0 = open_recording(c.dir);
  const auto last = r0.frames.back().file;
  fs::resize_file(last, fs::file_size(last) / 2);
  const auto r = open_recording(c.dir);
  ASSERT_EQ(r.frames.size(), c.frames - 1);
  EXPECT_NE(r.frames.back().file, last);
  for (const auto& f : r.frames) EXPECT_FALSE(minder::server::load_frame(f).empty());
}

TEST(RecordingCut, ATornLastLinkRecordIsLeftOut) {
  CutCopy c("link");
  const auto log = c.dir / "links/laser.mlink";
  const auto whole = minder::hw::read_link_log(log);
  ASSERT_FALSE(whole.chunks.empty());
  // Every cut inside the last record (header or payload) drops exactly that record.
  const auto size = fs::file_size(log);
  const auto last_record = 13 + whole.chunks.back().bytes.size();
  for (std::uintmax_t cut : {std::uintmax_t{1}, std::uintmax_t{5}, std::uintmax_t{last_record - 1}}) {
    fs::copy_file(kGolden / "links/laser.mlink", log, fs::copy_options::overwrite_existing);
    fs::resize_file(log, size - cut);
    const auto r = open_recording(c.dir);
    const auto it = std::find_if(r.links.begin(), r.links.end(), [](const auto& l) { return l.device == "laser"; });
    ASSERT_NE(it, r.links.end());
    EXPECT_EQ(it->chunks.size(), whole.chunks.size() - 1) << "cut " << cut;
  }
  EXPECT_THROW((void)minder::hw::read_link_log(log), RecordingError);  // without TornTail::drop
}

TEST(RecordingCut, DamageBeforeTheEndIsStillAnError) {
  CutCopy c("middle");
  const auto index = c.dir / "frames.jsonl";
  std::string text = slurp(index);
  const auto second_line = text.find('\n') + 1;
  text.replace(second_line, 1, "#");  // the second line is no JSON any more
  std::ofstream(index, std::ios::binary | std::ios::trunc) << text;
  try {
    (void)open_recording(c.dir);
    ADD_FAILURE() << "a damaged middle line was accepted";
  } catch (const RecordingError& e) {
    EXPECT_EQ(e.file(), index);
    EXPECT_EQ(e.offset(), second_line);
  }
}

TEST(RecordingCut, ABadLengthInTheLastLinkRecordIsNoCut) {
  CutCopy c("length");
  const auto log = c.dir / "links/laser.mlink";
  const auto whole = minder::hw::read_link_log(log);
  std::string data = slurp(log);
  const auto last = data.size() - (13 + whole.chunks.back().bytes.size());
  for (std::size_t i = 0; i < 4; ++i) data[last + 9 + i] = static_cast<char>(0xFF);  // length 0xFFFFFFFF
  std::ofstream(log, std::ios::binary | std::ios::trunc) << data;
  EXPECT_THROW((void)open_recording(c.dir), RecordingError);
}

}  // namespace
