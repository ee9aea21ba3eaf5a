// A pseudo-terminal pair in raw mode (openpty + cfmakeraw): the simulator (or a test) plays the
// device on the master, production code opens slave_path() like any serial device.
// The slave descriptor is kept open so the master does not read EIO while no driver is attached.
#pragma once

#include <string>

namespace minder::hw::sim {

class Pty {
 public:
  Pty();  // throws std::system_error when no pty can be allocated
  ~Pty();
  Pty(const Pty&) = delete;
  Pty& operator=(const Pty&) = delete;

  [[nodiscard]] int master_fd() const { return master_; }
  [[nodiscard]] const std::string& slave_path() const { return slave_path_; }
  // Hands the master descriptor over (the caller closes it); -1 afterwards.
  [[nodiscard]] int release_master();
  // Closes both ends: a driver on the slave sees the line hang up.
  void close();

 private:
  int master_ = -1;
  int slave_ = -1;
  std::string slave_path_;
};

}  // namespace minder::hw::sim
