// The recording reader: a recording directory built from the input — manifest.json (the input up
// to its first NUL), frames.jsonl (up to the second) and one link log (the rest) — opened with
// open_recording(), as minderd --replay and minder-eval replay open one. A bad recording may only
// ever be a RecordingError naming a file of the recording (never one outside it).
#include "fuzz_support.hpp"

#include <minder/hardware/record/link_log.hpp>
#include <minder/server/replay/recording.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

using minder::fuzz::require;
namespace fs = std::filesystem;

namespace {

void write(const fs::path& file, std::string_view bytes) {
  std::ofstream(file, std::ios::binary | std::ios::trunc).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// The directory, with three frame files the index may name (their content is not read here).
const fs::path& scratch_dir() {
  static const fs::path dir = [] {
    const char* tmp = std::getenv("TMPDIR");
    const fs::path d = fs::path(tmp ? tmp : "/tmp") / ("minder-fuzz-recording-" + std::to_string(::getpid()));
    fs::create_directories(d / "frames");
    fs::create_directories(d / "links");
    for (const char* name : {"000000.jpg", "000001.jpg", "000002.png"}) write(d / "frames" / name, "frame");
    return d;
  }();
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto [manifest, rest] = minder::fuzz::split_at_nul(minder::fuzz::as_text({data, size}));
  const auto [index, link] = minder::fuzz::split_at_nul(rest);
  const fs::path& dir = scratch_dir();
  write(dir / "manifest.json", manifest);
  write(dir / "frames.jsonl", index);
  write(dir / "links" / "ptz.mlink", link);
  try {
    const auto r = minder::server::open_recording(dir);
    for (const auto& f : r.frames) require(f.file.string().rfind(dir.string(), 0) == 0, "frames lie inside the recording");
    for (const auto& l : r.links)
      for (const auto& c : l.chunks) require(!c.bytes.empty() && c.bytes.size() <= minder::hw::kMaxChunk, "chunk size within 1..kMaxChunk");
  } catch (const minder::hw::RecordingError& e) {
    require(e.file().string().rfind(dir.string(), 0) == 0, "the error names a file of the recording");
  }
  return 0;
}
