// Resident set size of this process, for the benchmarks that report memory.
#pragma once

#include <fstream>
#include <string>

namespace minder::eval {

// VmRSS of /proc/self/status in MiB; 0 when /proc is unavailable.
inline double rss_mb() {
  std::ifstream in("/proc/self/status");
  std::string key;
  while (in >> key) {
    if (key == "VmRSS:") {
      double kb = 0;
      in >> kb;
      return kb / 1024.0;
    }
    in.ignore(4096, '\n');
  }
  return 0;
}

}  // namespace minder::eval
