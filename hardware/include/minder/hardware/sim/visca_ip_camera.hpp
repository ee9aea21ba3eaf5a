// A Sony VISCA-over-IP camera as pure behaviour: datagrams in → datagrams out, plus time passing.
// The VISCA behaviour is ViscaDevice's (sockets, motion, inquiries, error replies); this adds the
// camera's side of the IP session:
//  - RESET (control command 01) is answered with the control reply 01 and forgets the last number;
//  - a VISCA command or inquiry numbered at or below the last one performed is not performed again
//    and is answered with ERROR 0F 01 (how the camera answers a retransmission);
//  - every reply carries the sequence number of the message it answers; a completion that comes
//    later (an absolute move reaching its target) carries its command's number;
//  - broadcasts (88 …) are not available over IP and get no reply; a datagram of a type the camera
//    does not take is answered with ERROR 0F 02; undecodable datagrams are ignored.
// No I/O, no threads: ViscaIpSim (visca_ip_sim.hpp) puts one on a loopback UDP port.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include <minder/hardware/codec/visca_ip.hpp>
#include <minder/hardware/sim/visca_device.hpp>

namespace minder::hw::sim {

struct IpCameraCounters {
  std::uint64_t datagrams = 0;        // decodable datagrams received
  std::uint64_t resets = 0;
  std::uint64_t performed = 0;        // VISCA messages handed to the head
  std::uint64_t repeats_refused = 0;  // answered with ERROR 0F 01
  std::uint64_t types_refused = 0;    // answered with ERROR 0F 02
  std::uint64_t malformed = 0;
};

class ViscaIpCamera {
 public:
  explicit ViscaIpCamera(ViscaDevice::Params params);

  void receive(ByteView datagram, SimTime now, std::vector<Bytes>& out);
  void advance(SimTime now, std::vector<Bytes>& out);

  [[nodiscard]] ViscaDevice& head() { return head_; }
  [[nodiscard]] const ViscaDevice& head() const { return head_; }
  [[nodiscard]] IpCameraCounters counters() const { return counters_; }

 private:
  // Frames the head's output into replies; `answering` is the message being answered (nullopt
  // while time passes: completions then carry the number of the command on their socket).
  void emit(const Bytes& head_output, std::optional<std::uint32_t> answering, std::vector<Bytes>& out);

  ViscaDevice head_;
  visca::Framer framer_;
  std::optional<std::uint32_t> last_performed_;
  std::array<std::uint32_t, 2> socket_sequence_{};
  IpCameraCounters counters_;
};

}  // namespace minder::hw::sim
