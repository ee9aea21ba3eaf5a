#include <minder/hardware/sim/clock.hpp>

namespace minder::hw::sim {

SimClock steady_clock(double rate) {
  const auto start = std::chrono::steady_clock::now();
  return [start, rate] {
    const auto real = std::chrono::steady_clock::now() - start;
    return SimTime(static_cast<SimTime::rep>(static_cast<double>(SimTime(real).count()) * rate));
  };
}

}  // namespace minder::hw::sim
