#include <minder/hardware/sim/pty.hpp>

#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <system_error>

namespace minder::hw::sim {

Pty::Pty() {
  std::array<char, 128> name{};
  if (::openpty(&master_, &slave_, name.data(), nullptr, nullptr) != 0)
    throw std::system_error(errno, std::generic_category(), "openpty");
  // Raw from the start: no echo of what the device writes, no CR/LF translation.
  termios t{};
  ::tcgetattr(slave_, &t);
  ::cfmakeraw(&t);
  ::tcsetattr(slave_, TCSANOW, &t);
  slave_path_ = name.data();
}

Pty::~Pty() { close(); }

int Pty::release_master() {
  const int fd = master_;
  master_ = -1;
  return fd;
}

void Pty::close() {
  if (master_ >= 0) ::close(master_);
  if (slave_ >= 0) ::close(slave_);
  master_ = slave_ = -1;
}

}  // namespace minder::hw::sim
