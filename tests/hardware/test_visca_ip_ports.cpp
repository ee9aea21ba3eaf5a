// The network ports' lifetime: a port destroyed straight after close() (LinkEngine destroys it in
// the next strand turn) while its own receive, retransmit timer or connect is still pending.
// Those completions run after the destruction; they must find the port's state alive (under
// AddressSanitizer a use after free fails the test) and nothing may be left waiting once they ran.
#include <gtest/gtest.h>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/ip/udp.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/strand.hpp>

#include <chrono>
#include <memory>

#include <minder/hardware/visca_ip_port.hpp>

namespace {

using namespace std::chrono_literals;
namespace net = boost::asio;
using minder::hw::BytePort;

// Opens a port with `opener` on a strand, closes and destroys it in later strand turns, and runs
// the io_context until no work is left: it must return, every pending completion having run.
void open_close_destroy(const minder::hw::PortOpener& opener) {
  net::io_context io;
  const net::any_io_executor strand = net::make_strand(io);
  std::shared_ptr<BytePort> port;
  bool destroyed = false;
  net::post(strand, [&] {
    boost::system::error_code ec;
    port = opener(strand, ec);
    ASSERT_FALSE(ec) << ec.message();
    ASSERT_TRUE(port);
    net::post(strand, [&] {
      port->close();
      net::post(strand, [&] {
        port.reset();
        destroyed = true;
      });
    });
  });
  io.run_for(10s);
  EXPECT_TRUE(destroyed);
  EXPECT_TRUE(io.stopped()) << "a completion of the destroyed port is still pending";
}

TEST(ViscaIpPorts, AUdpPortDestroyedRightAfterCloseOutlivesItsPendingReceiveAndTimer) {
  net::io_context camera_io;
  net::ip::udp::socket silent_camera(camera_io, {net::ip::make_address("127.0.0.1"), 0});  // never answers
  minder::hw::ViscaIpParams params;
  params.retransmit_timeout = 50ms;
  open_close_destroy(minder::hw::visca_udp_opener("127.0.0.1", silent_camera.local_endpoint().port(), params));
}

TEST(ViscaIpPorts, ATcpPortDestroyedWhileConnectingOutlivesItsPendingConnectAndDeadline) {
  net::io_context camera_io;
  net::ip::tcp::acceptor camera(camera_io, {net::ip::make_address("127.0.0.1"), 0});  // listens, never accepts
  open_close_destroy(minder::hw::tcp_opener("127.0.0.1", camera.local_endpoint().port(), 500ms));
}

}  // namespace
