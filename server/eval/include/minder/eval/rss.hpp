// Resident set size of a process, for the benchmarks that report memory.
#pragma once

#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

namespace minder::eval {

// VmRSS in MiB from a /proc/PID/status file; nullopt when it cannot be read or has no VmRSS
// (the process is gone, or a zombie).
inline std::optional<double> vm_rss_mb(const std::filesystem::path& status_file) {
  std::ifstream in(status_file);
  std::string key;
  while (in >> key) {
    if (key == "VmRSS:") {
      double kb = 0;
      in >> kb;
      return kb / 1024.0;
    }
    in.ignore(4096, '\n');
  }
  return std::nullopt;
}

// This process's VmRSS in MiB; 0 when /proc is unavailable.
inline double rss_mb() { return vm_rss_mb("/proc/self/status").value_or(0.0); }

}  // namespace minder::eval
