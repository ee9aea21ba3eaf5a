// A simulated network PTZ camera on 127.0.0.1, on its own thread: ViscaIpCamera on a UDP port
// (Sony VISCA over IP), or its VISCA head on a TCP listener (the raw TCP variant: plain VISCA
// bytes, one client at a time, a new connection replacing the old). Every `tick` the head
// advances to `clock()`.
//
// Faults, for tests and demos of a bad network (UDP only): datagrams to the camera are lost with
// probability drop_in; datagrams from it are lost (drop_out), sent twice (duplicate) or held back
// and sent after the next one — or one tick later when none follows — (reorder); the completions
// the camera sends on its own when a move ends are lost with drop_completions. The decisions
// come from a generator seeded with `seed`, drawn in a fixed order per datagram, so a seed gives
// the same decision for the n-th datagram every run.
//
// Thread-safety: every public member may be called from any thread; with() serialises with the
// host thread.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <mutex>

#include <minder/hardware/sim/clock.hpp>
#include <minder/hardware/sim/visca_ip_camera.hpp>

namespace minder::hw::sim {

enum class IpTransport { udp, tcp };

struct DatagramFaults {
  double drop_in = 0.0;
  double drop_out = 0.0;
  double duplicate = 0.0;
  double reorder = 0.0;
  double drop_completions = 0.0;
  std::uint64_t seed = 1;
};

struct ViscaIpSimParams {
  IpTransport transport = IpTransport::udp;
  std::uint16_t port = 0;  // 0 = a free port, chosen at construction and kept across unplug/replug
  DatagramFaults faults;
  SimClock clock = steady_clock();
  std::chrono::milliseconds tick{5};
};

struct ViscaIpSimCounters {
  IpCameraCounters camera;           // UDP session counters
  std::uint64_t received = 0;        // datagrams (UDP) or reads (TCP) that reached the camera
  std::uint64_t sent = 0;            // datagrams or writes that left it
  std::uint64_t dropped_in = 0, dropped_out = 0, duplicated = 0, reordered = 0;
  std::uint64_t connections = 0;     // TCP clients accepted
};

class ViscaIpSim {
 public:
  // Throws std::system_error when the port cannot be bound.
  explicit ViscaIpSim(ViscaDevice::Params head = {}, ViscaIpSimParams params = {});
  ~ViscaIpSim();
  ViscaIpSim(const ViscaIpSim&) = delete;
  ViscaIpSim& operator=(const ViscaIpSim&) = delete;

  [[nodiscard]] std::uint16_t port() const;
  [[nodiscard]] IpTransport transport() const;
  // The camera leaves the network: its socket closes (UDP senders get "port unreachable", TCP
  // connections are reset). Blocks until done.
  void unplug();
  // Back on the same port, head state kept. Throws std::system_error when the port was taken.
  void replug();
  // Powered but silent: input is swallowed and nothing is sent (no "port unreachable" either).
  void set_muted(bool muted);
  void set_faults(const DatagramFaults& faults);
  [[nodiscard]] ViscaIpSimCounters counters() const;

  // Runs f(head) under the host's lock.
  template <class F>
  auto with(F&& f) {
    std::lock_guard lock(mutex());
    return f(camera().head());
  }

 private:
  [[nodiscard]] std::mutex& mutex();
  [[nodiscard]] ViscaIpCamera& camera();

  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace minder::hw::sim
