// A session of the simulated robot recorded by the real minderd (`--source sim --record`, the
// default config: the household enrolled and trained during it, the master followed), lossless
// (PNG), for the tests that replay a live run. Not thread-safe.
#pragma once

#include "support/child_process.hpp"
#include "support/project_binaries.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <string>

namespace minder::test {

// Records `frames` frames into `recording` with `data_dir` as minderd's data directory; a
// failed run fails the calling test (check with ASSERT_NO_FATAL_FAILURE).
inline void record_sim_session(const std::filesystem::path& recording, const std::filesystem::path& data_dir, int frames) {
  ChildProcess minderd({kMinderd, "--source", "sim", "--listen", "127.0.0.1:0", "--data-dir", data_dir.string(), "--log-level",
                        "warn", "--record", recording.string(), "--record-format", "png", "--record-frames",
                        std::to_string(frames)});
  ASSERT_EQ(minderd.wait(std::chrono::seconds(300)), 0) << minderd.err();
}

}  // namespace minder::test
