// Simulation time for the device simulators. A SimClock returns the time since the simulation
// started; the simulators advance their motion with it, so a simulated run can go faster than real
// time (scaled clock) or be stepped deterministically (ManualClock).
#pragma once

#include <atomic>
#include <chrono>
#include <functional>

namespace minder::hw::sim {

using SimTime = std::chrono::nanoseconds;
using SimClock = std::function<SimTime()>;

// Real (steady) time since the call, multiplied by `rate`. Thread-safe.
[[nodiscard]] SimClock steady_clock(double rate = 1.0);

// Time that moves only when told to. Thread-safe; the clock() it hands out must not outlive it.
class ManualClock {
 public:
  void advance(SimTime d) { now_.fetch_add(d.count()); }
  [[nodiscard]] SimTime now() const { return SimTime(now_.load()); }
  [[nodiscard]] SimClock clock() const {
    return [this] { return now(); };
  }

 private:
  std::atomic<SimTime::rep> now_{0};
};

}  // namespace minder::hw::sim
