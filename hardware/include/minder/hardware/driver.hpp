// What every device driver offers, whatever its protocol: start on its strand, stop into the safe
// state, and a thread-safe snapshot of its link. Drivers are shared objects: create them with their
// factory (ptz.hpp, laser.hpp, motors.hpp, sonar.hpp) and keep the shared_ptr.
#pragma once

#include <functional>
#include <future>
#include <string>

#include <minder/hardware/link_state.hpp>
#include <minder/hardware/port_opener.hpp>

namespace minder::hw {

// Called on the driver's strand when the driver leaves normal operation unexpectedly: the link was
// lost or failed, or (motors) the command watchdog expired. The text says what happened.
using SafetyHook = std::function<void(const std::string& what)>;

class Driver {
 public:
  virtual ~Driver() = default;
  // Set before start(); called from the driver's strand.
  virtual void set_safety_hook(SafetyHook hook) = 0;
  // Opens the port (posting to the strand) and keeps it open, reconnecting with backoff.
  virtual void start() = 0;
  // Any thread: puts the device in its safe state, writes that out (bounded by
  // LinkParams::stop_flush_timeout), closes the port and stops reconnecting. The future becomes
  // ready when that is done; it needs the executor to be running.
  virtual std::future<void> stop() = 0;
  // Any thread.
  [[nodiscard]] virtual LinkState link_state() const = 0;
};

}  // namespace minder::hw
