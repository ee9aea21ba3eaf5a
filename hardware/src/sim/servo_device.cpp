#include <minder/hardware/sim/servo_device.hpp>

namespace minder::hw::sim {

double ServoState::wheel_speed(unsigned channel, const servo::WheelCalibration& c) const {
  if (channel >= channels.size() || !channels[channel].pulse_us) return 0.0;
  return servo::speed_for_pulse(*channels[channel].pulse_us, c);
}

void ServoDevice::receive(ByteView in, SimTime now, Bytes&) {
  for (const auto& e : decoder_.feed(in)) {
    ++state_.commands;
    if (e.channel >= state_.channels.size() || e.speed) continue;
    auto& ch = state_.channels[e.channel];
    ch.pulse_us = e.pulse_us;
    ++ch.updates;
    ch.last_update = now;
  }
  state_.discarded = decoder_.discarded();
}

void ServoDevice::on_replug() {
  for (auto& ch : state_.channels) ch.pulse_us.reset();
  ++state_.power_cycles;
}

}  // namespace minder::hw::sim
