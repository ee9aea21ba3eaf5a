#include <minder/hardware/sim/rflex_device.hpp>

#include <algorithm>
#include <cmath>

namespace minder::hw::sim {

void RflexDevice::receive(ByteView in, SimTime now, Bytes& out) {
  for (const auto& p : framer_.feed(in)) {
    ++state_.packets;
    if (p.port == rflex::kPortSonar && p.opcode == rflex::kSonarRun && p.data.size() == 13) {
      state_.running = p.data[12] != 0;
      next_ = now;
    }
  }
  state_.discarded = framer_.discarded();
  advance(now, out);
}

void RflexDevice::advance(SimTime now, Bytes& out) {
  if (!state_.running || now < next_) return;
  next_ = now + params_.report_period;
  rflex::SonarReport r;
  r.timestamp = ++timestamp_;
  for (unsigned i = 0; i < 16; ++i) {
    const auto m = params_.range ? params_.range(i) : std::nullopt;
    // No echo reads as the longest range the 16-bit field holds.
    const double counts = m ? std::round(*m * params_.counts_per_m) : 65535.0;
    r.readings.push_back({static_cast<std::uint8_t>(params_.first_raw_index + i),
                          static_cast<std::uint16_t>(std::clamp(counts, 0.0, 65535.0))});
  }
  const auto wire = rflex::encode(rflex::sonar_report(r));
  out.insert(out.end(), wire.begin(), wire.end());
  ++state_.reports_sent;
}

}  // namespace minder::hw::sim
