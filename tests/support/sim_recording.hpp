// A session of the simulated robot recorded by the real minderd (`--source sim --record`, the
// default config: the household enrolled and trained during it, the master followed), lossless
// (PNG), for the tests that replay a live run. Not thread-safe.
#pragma once

#include "support/child_process.hpp"
#include "support/project_binaries.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>

namespace minder::test {

// Whether the recorded messages name the master (an `identity` message with role master).
inline bool names_the_master(const std::filesystem::path& recording) {
  std::ifstream in(recording / "messages.jsonl");
  for (std::string line; std::getline(in, line);) {
    const auto m = nlohmann::json::parse(line);
    if (m.value("type", "") == "identity" && m.value("role", "") == "master") return true;
  }
  return false;
}

// Records `frames` frames into `recording` with `data_dir` as minderd's data directory; a failed
// run fails the calling test (check with ASSERT_NO_FATAL_FAILURE). The household's model trains
// at a low priority beside the real-time session, so on a busy machine it can come too late for
// the live run to name the master: such a session has nothing to reproduce and is recorded again
// (at most `sessions` times; the last one is kept either way).
inline void record_sim_session(const std::filesystem::path& recording, const std::filesystem::path& data_dir, int frames,
                               int sessions = 3) {
  for (int session = 0; session < sessions; ++session) {
    std::filesystem::remove_all(recording);
    std::filesystem::remove_all(data_dir);
    ChildProcess minderd({kMinderd, "--source", "sim", "--listen", "127.0.0.1:0", "--data-dir", data_dir.string(),
                          "--log-level", "warn", "--record", recording.string(), "--record-format", "png",
                          "--record-frames", std::to_string(frames)});
    ASSERT_EQ(minderd.wait(std::chrono::seconds(300)), 0) << minderd.err();
    if (names_the_master(recording)) return;
  }
}

}  // namespace minder::test
