// Paths of the project's executables in the build tree (MINDER_BIN_DIR, set by tests/CMakeLists.txt)
// for tests that start them as child processes.
#pragma once

#include <string>

namespace minder::test {

inline const std::string kMinderd = std::string(MINDER_BIN_DIR) + "/minderd";
inline const std::string kMinderEval = std::string(MINDER_BIN_DIR) + "/minder-eval";
inline const std::string kMinderDevsim = std::string(MINDER_BIN_DIR) + "/minder-devsim";

}  // namespace minder::test
