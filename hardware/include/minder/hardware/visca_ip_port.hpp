// Byte ports to VISCA cameras on the network, so the VISCA driver (ptz.hpp) runs unchanged over
// IP: it writes VISCA packets and reads VISCA replies as it does on RS-232.
//
// visca_udp_opener: Sony's VISCA over IP (UDP, port 52381). Each VISCA packet the driver writes
// travels as one datagram with the 8-byte header (codec/visca_ip.hpp); the session
// (net/visca_ip_session.hpp) sends RESET when the port opens, keeps one message in flight, resends
// it every `retransmit_timeout` under the same sequence number and hands the driver each reply
// once. The port is ready when RESET is acknowledged; when RESET or any later message stays
// unanswered after `max_retransmits` resends, the port fails with net::error::timed_out (an open
// failure before ready, a lost link after). ICMP "port unreachable" fails it with
// connection_refused. A write completes when its packet is on the wire, which waits for the reply
// to the message before it (stop-and-wait).
//
// tcp_opener: the raw TCP variant some cameras offer — plain VISCA bytes on a TCP stream, no
// header. The port is ready when the connect succeeded within `connect_timeout`.
//
// Host names are resolved on each open attempt (blocking the strand while the resolver works;
// give an address to avoid it). Ports are used from the strand they were opened on.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

#include <minder/hardware/byte_port.hpp>

namespace minder::hw {

struct ViscaIpParams {
  std::chrono::milliseconds retransmit_timeout{150};  // wait for a reply before resending
  unsigned max_retransmits = 3;                       // resends before the camera counts as gone
  std::chrono::milliseconds connect_timeout{1000};    // TCP connect deadline

  bool operator==(const ViscaIpParams&) const = default;
};

[[nodiscard]] PortOpener visca_udp_opener(std::string host, std::uint16_t port, ViscaIpParams params = {});
[[nodiscard]] PortOpener tcp_opener(std::string host, std::uint16_t port, std::chrono::milliseconds connect_timeout);

}  // namespace minder::hw
