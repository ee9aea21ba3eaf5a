// Pololu Micro Serial Servo Controller: Pololu-mode and Mini SSC II-mode command bytes, the
// wheel-speed ↔ pulse-width mapping for continuous-rotation servos / RC motor drivers, and a
// decoder for the controller side (used by the simulator). Pure; no I/O. The controller never replies.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <minder/hardware/codec/bytes.hpp>

namespace minder::hw::servo {

enum class Protocol { pololu, minissc };

inline constexpr double kMinPulseUs = 250.0;   // Pololu absolute 500 in 0.5 µs units
inline constexpr double kMaxPulseUs = 2750.0;  // Pololu absolute 5500

// One wheel's calibration: speed v ∈ [-1, 1] → pulse = neutral + (reversed ? -v : v) · range.
struct WheelCalibration {
  double neutral_us = 1500.0;
  double range_us = 200.0;  // |Δ pulse| at full speed
  bool reversed = false;    // mirrored wheel

  bool operator==(const WheelCalibration&) const = default;
};

[[nodiscard]] double pulse_for_speed(double speed, const WheelCalibration& c);  // speed clamped to [-1, 1]
[[nodiscard]] double speed_for_pulse(double pulse_us, const WheelCalibration& c);

// Mini SSC II position 0..254 (127 = neutral 1.5 ms), `us_per_step` microseconds per step.
inline constexpr double kMiniSscUsPerStep = 500.0 / 127.0;
[[nodiscard]] std::uint8_t minissc_position(double pulse_us, double us_per_step = kMiniSscUsPerStep);
[[nodiscard]] double minissc_pulse(std::uint8_t position, double us_per_step = kMiniSscUsPerStep);

// Pololu mode (data bytes 0x00..0x7F).
[[nodiscard]] Bytes pololu_set_parameters(unsigned channel, bool on, bool reverse, unsigned range);
[[nodiscard]] Bytes pololu_set_speed(unsigned channel, unsigned speed);
// Command 4, value = 2 · pulse µs (500..5500); turns the servo on.
[[nodiscard]] Bytes pololu_absolute(unsigned channel, double pulse_us);
// Mini SSC II: FF servo position.
[[nodiscard]] Bytes minissc_command(unsigned channel, double pulse_us,
                                    double us_per_step = kMiniSscUsPerStep);

// The command for `pulse_us` in either protocol.
[[nodiscard]] Bytes position_command(Protocol p, unsigned channel, double pulse_us,
                                     double us_per_step = kMiniSscUsPerStep);

// What the controller understood.
struct ServoEvent {
  unsigned channel = 0;
  std::optional<double> pulse_us;  // new pulse; nullopt = servo switched off
  std::optional<unsigned> speed;   // Pololu set-speed
};

// Controller-side decoder. Malformed sequences (a data byte ≥ 0x80 in Pololu mode, an unknown
// command, a stray byte outside a command) are discarded and counted.
class Decoder {
 public:
  explicit Decoder(Protocol p, double us_per_step = kMiniSscUsPerStep) : protocol_(p), us_per_step_(us_per_step) {}
  std::vector<ServoEvent> feed(ByteView bytes);
  [[nodiscard]] std::uint64_t discarded() const { return discarded_; }

 private:
  void decode_pololu(std::vector<ServoEvent>& out);
  Protocol protocol_;
  double us_per_step_;
  Bytes partial_;
  std::uint64_t discarded_ = 0;
};

}  // namespace minder::hw::servo
