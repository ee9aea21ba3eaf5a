// Small file systems for storage-fault tests, in a mount namespace of the test process's own
// (unshare(CLONE_NEWNS)): the mounts are seen by this process and the children it starts, and
// vanish with it. Needs CAP_SYS_ADMIN (root in a container that allows mounts); otherwise
// enter() returns why not, for GTEST_SKIP. Call enter() before any thread starts.
#pragma once

#include <sched.h>
#include <sys/mount.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

namespace minder::test {

// nullopt when this process now has a private mount namespace, else the reason it has not.
inline std::optional<std::string> enter_private_mount_namespace() {
  if (::unshare(CLONE_NEWNS) != 0)
    return std::string("a private mount namespace is not permitted here (unshare: ") + std::strerror(errno) + ")";
  if (::mount("none", "/", nullptr, MS_REC | MS_PRIVATE, nullptr) != 0)
    return std::string("cannot make / private (mount: ") + std::strerror(errno) + ")";
  return std::nullopt;
}

// A tmpfs of `bytes` at `dir` (created); nullopt on success, else the reason.
inline std::optional<std::string> mount_small_tmpfs(const std::filesystem::path& dir, std::size_t bytes) {
  std::filesystem::create_directories(dir);
  const std::string options = "size=" + std::to_string(bytes) + ",mode=0700";
  if (::mount("tmpfs", dir.c_str(), "tmpfs", 0, options.c_str()) != 0)
    return std::string("cannot mount a tmpfs (mount: ") + std::strerror(errno) + ")";
  return std::nullopt;
}

// Makes `dir` read-only for every new open by path: a read-only bind mount of it over itself.
// Files the server already holds open stay writable through their descriptors (a remount of the
// whole file system would be refused while they are open), so this is what a server sees of a
// data directory turned read-only under it for every file it opens from then on.
inline std::optional<std::string> bind_read_only(const std::filesystem::path& dir) {
  if (::mount(dir.c_str(), dir.c_str(), nullptr, MS_BIND, nullptr) != 0 ||
      ::mount(nullptr, dir.c_str(), nullptr, MS_REMOUNT | MS_BIND | MS_RDONLY, nullptr) != 0)
    return std::string("cannot bind-mount read-only (mount: ") + std::strerror(errno) + ")";
  return std::nullopt;
}

// Writes zeros to `file` until the file system is full; returns the bytes written.
inline std::size_t fill_file_system(const std::filesystem::path& file) {
  std::FILE* f = std::fopen(file.c_str(), "wb");
  if (!f) return 0;
  static const char block[4096] = {};
  std::size_t written = 0;
  std::setvbuf(f, nullptr, _IONBF, 0);
  for (std::size_t n; (n = std::fwrite(block, 1, sizeof block, f)) > 0;) {
    written += n;
    if (n < sizeof block) break;
  }
  // The last partial blocks: byte by byte until nothing fits.
  while (std::fwrite(block, 1, 1, f) == 1) ++written;
  std::fclose(f);
  return written;
}

}  // namespace minder::test
