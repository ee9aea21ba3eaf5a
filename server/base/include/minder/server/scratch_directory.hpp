// ScratchDirectory — a new, empty directory under the system's temporary directory, removed with
// everything in it when the object goes: the throw-away home of a gallery that must not touch the
// user's (an evaluation's household, minderd --replay's enrolments).
//
// Not copyable or movable (it owns the directory it names).
#pragma once

#include <filesystem>
#include <string>

namespace minder::server {

class ScratchDirectory {
 public:
  // `prefix` starts the directory's name. Throws std::runtime_error when it cannot be created.
  explicit ScratchDirectory(const std::string& prefix);
  ~ScratchDirectory();
  ScratchDirectory(const ScratchDirectory&) = delete;
  ScratchDirectory& operator=(const ScratchDirectory&) = delete;

  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace minder::server
