// A simulated device as pure behaviour: bytes in → bytes out, plus time passing. No I/O, no
// threads; SimHost (sim_host.hpp) puts one on a pseudo-terminal. Models are not thread-safe; the
// host serialises every call under its mutex.
#pragma once

#include <minder/hardware/codec/bytes.hpp>
#include <minder/hardware/sim/clock.hpp>

namespace minder::hw::sim {

class DeviceModel {
 public:
  virtual ~DeviceModel() = default;
  // Bytes the driver wrote; the device's answers are appended to `out`.
  virtual void receive(ByteView in, SimTime now, Bytes& out) = 0;
  // Time passed up to `now` (monotonic): motion, scheduled output appended to `out`.
  virtual void advance(SimTime now, Bytes& out) = 0;
  // The cable was plugged back in. Devices powered through it reboot here.
  virtual void on_replug() {}
};

}  // namespace minder::hw::sim
