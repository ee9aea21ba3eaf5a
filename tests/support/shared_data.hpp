// Locating the read-only evaluation data in ../shared/data (never copied into the repository).
// MINDER_SHARED_DATA overrides the default path next to the source tree. Tests that need it
// call MINDER_REQUIRE_SHARED_DATA(rel) and are skipped with a clear message when it is absent.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

namespace minder::test {

inline std::filesystem::path shared_data_root() {
  if (const char* env = std::getenv("MINDER_SHARED_DATA"); env && *env) return env;
  return MINDER_DEFAULT_SHARED_DATA;
}

inline std::optional<std::filesystem::path> shared_data(const std::string& rel) {
  auto p = shared_data_root() / rel;
  std::error_code ec;
  if (std::filesystem::exists(p, ec)) return p;
  return std::nullopt;
}

}  // namespace minder::test

#define MINDER_REQUIRE_SHARED_DATA(var, rel)                                                  \
  const auto var##_opt = ::minder::test::shared_data(rel);                                    \
  if (!var##_opt) GTEST_SKIP() << "shared data not found: " << (::minder::test::shared_data_root() / (rel)) \
                               << " (set MINDER_SHARED_DATA)";                                \
  const std::filesystem::path var = *var##_opt
