// A raw pty for tests that play a device by hand: production code opens slave_path() (the same
// path a USB serial adapter would have), the test reads and writes master() with Asio.
#pragma once

#include <string>

#include <boost/asio/any_io_executor.hpp>
#include <boost/asio/posix/stream_descriptor.hpp>

#include <minder/hardware/sim/pty.hpp>

namespace minder::test {

class PtyPair {
 public:
  explicit PtyPair(const boost::asio::any_io_executor& executor) : master_(executor) {
    master_.assign(pty_.release_master());
  }
  [[nodiscard]] const std::string& slave_path() const { return pty_.slave_path(); }
  [[nodiscard]] boost::asio::posix::stream_descriptor& master() { return master_; }

 private:
  hw::sim::Pty pty_;
  boost::asio::posix::stream_descriptor master_;
};

}  // namespace minder::test
