// A simulated Pololu Micro Serial Servo Controller (Pololu or Mini SSC II mode, 8 channels) that
// records the pulses it was told to produce. It never transmits, like the real one. Replugging
// power-cycles it: every servo off.
#pragma once

#include <array>
#include <optional>

#include <minder/hardware/codec/servo.hpp>
#include <minder/hardware/sim/device_model.hpp>
#include <minder/hardware/sim/sim_host.hpp>

namespace minder::hw::sim {

struct ServoChannel {
  std::optional<double> pulse_us;  // nullopt = off (no pulses)
  std::uint64_t updates = 0;
  SimTime last_update{0};
};

struct ServoState {
  std::array<ServoChannel, 8> channels{};
  std::uint64_t commands = 0;
  std::uint64_t discarded = 0;
  std::uint64_t power_cycles = 0;

  // The speed a wheel on `channel` turns at (0 when its servo is off).
  [[nodiscard]] double wheel_speed(unsigned channel, const servo::WheelCalibration& c) const;
};

class ServoDevice final : public DeviceModel {
 public:
  struct Params {
    servo::Protocol protocol = servo::Protocol::pololu;
    double minissc_us_per_step = servo::kMiniSscUsPerStep;
  };
  explicit ServoDevice(Params p) : decoder_(p.protocol, p.minissc_us_per_step) {}

  void receive(ByteView in, SimTime now, Bytes& out) override;
  void advance(SimTime, Bytes&) override {}
  void on_replug() override;
  [[nodiscard]] const ServoState& state() const { return state_; }

 private:
  servo::Decoder decoder_;
  ServoState state_;
};

using ServoSim = Simulator<ServoDevice>;

}  // namespace minder::hw::sim
