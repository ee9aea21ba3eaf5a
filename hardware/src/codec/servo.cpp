#include <minder/hardware/codec/servo.hpp>

#include <algorithm>
#include <cmath>

namespace minder::hw::servo {

double pulse_for_speed(double speed, const WheelCalibration& c) {
  const double v = std::clamp(speed, -1.0, 1.0) * (c.reversed ? -1.0 : 1.0);
  return std::clamp(c.neutral_us + v * c.range_us, kMinPulseUs, kMaxPulseUs);
}

double speed_for_pulse(double pulse_us, const WheelCalibration& c) {
  if (c.range_us <= 0.0) return 0.0;
  const double v = (pulse_us - c.neutral_us) / c.range_us * (c.reversed ? -1.0 : 1.0);
  return std::clamp(v, -1.0, 1.0);
}

std::uint8_t minissc_position(double pulse_us, double us_per_step) {
  const double pos = 127.0 + std::round((pulse_us - 1500.0) / us_per_step);
  return static_cast<std::uint8_t>(std::clamp(pos, 0.0, 254.0));
}

double minissc_pulse(std::uint8_t position, double us_per_step) {
  return 1500.0 + (static_cast<double>(position) - 127.0) * us_per_step;
}

Bytes pololu_set_parameters(unsigned channel, bool on, bool reverse, unsigned range) {
  const auto data = static_cast<std::uint8_t>((on ? 0x40 : 0) | (reverse ? 0x20 : 0) | (range & 0x1F));
  return {0x80, 0x01, 0x00, static_cast<std::uint8_t>(channel & 0x7F), data};
}

Bytes pololu_set_speed(unsigned channel, unsigned speed) {
  return {0x80, 0x01, 0x01, static_cast<std::uint8_t>(channel & 0x7F), static_cast<std::uint8_t>(speed & 0x7F)};
}

Bytes pololu_absolute(unsigned channel, double pulse_us) {
  const auto value = static_cast<unsigned>(std::clamp(std::lround(pulse_us * 2.0), 500L, 5500L));
  return {0x80, 0x01, 0x04, static_cast<std::uint8_t>(channel & 0x7F), static_cast<std::uint8_t>(value >> 7),
          static_cast<std::uint8_t>(value & 0x7F)};
}

Bytes minissc_command(unsigned channel, double pulse_us, double us_per_step) {
  return {0xFF, static_cast<std::uint8_t>(channel & 0xFF), minissc_position(pulse_us, us_per_step)};
}

Bytes position_command(Protocol p, unsigned channel, double pulse_us, double us_per_step) {
  return p == Protocol::pololu ? pololu_absolute(channel, pulse_us) : minissc_command(channel, pulse_us, us_per_step);
}

std::vector<ServoEvent> Decoder::feed(ByteView bytes) {
  std::vector<ServoEvent> out;
  for (const std::uint8_t b : bytes) {
    if (protocol_ == Protocol::minissc) {
      if (b == 0xFF) {
        discarded_ += partial_.size();
        partial_.assign(1, b);
      } else if (partial_.empty()) {
        ++discarded_;
      } else {
        partial_.push_back(b);
        if (partial_.size() == 3) {
          // Servos 8..15 are the same outputs at double range: same pulse width per step × 2.
          const unsigned servo = partial_[1] & 0x0F;
          const double step = servo >= 8 ? us_per_step_ * 2.0 : us_per_step_;
          out.push_back({servo & 0x07, minissc_pulse(partial_[2], step), std::nullopt});
          partial_.clear();
        }
      }
      continue;
    }
    if (b == 0x80) {
      discarded_ += partial_.size();
      partial_.assign(1, b);
      continue;
    }
    if (partial_.empty() || b > 0x7F) {
      discarded_ += partial_.size() + 1;
      partial_.clear();
      continue;
    }
    partial_.push_back(b);
    decode_pololu(out);
  }
  return out;
}

void Decoder::decode_pololu(std::vector<ServoEvent>& out) {
  // 80 01 cmd servo data…: commands 0,1,2 carry one data byte, 3,4,5 two.
  if (partial_.size() < 3) return;
  if (partial_[1] != 0x01 || partial_[2] > 5) {
    discarded_ += partial_.size();
    partial_.clear();
    return;
  }
  const std::size_t need = partial_[2] <= 2 ? 5 : 6;
  if (partial_.size() < need) return;
  ServoEvent e;
  e.channel = partial_[3];
  switch (partial_[2]) {
    case 0:
      // Set parameters: bit 6 = on; switching off stops the pulses.
      if ((partial_[4] & 0x40) == 0) {
        out.push_back(e);
      }
      break;
    case 1:
      e.speed = partial_[4];
      out.push_back(e);
      break;
    case 4:
    case 5: e.pulse_us = static_cast<double>((partial_[4] << 7) | partial_[5]) / 2.0; out.push_back(e); break;
    case 2:
      // 7-bit position at the default range 15 (≈ 90°): 0..127 spans 1.0..2.0 ms around 63.5.
      e.pulse_us = 1500.0 + (partial_[4] - 63.5) / 63.5 * 500.0;
      out.push_back(e);
      break;
    default:
      // 8-bit position at the default range 15 (≈ 180°): 0..255 spans 0.5..2.5 ms around 127.5.
      e.pulse_us = 1500.0 + (((partial_[4] & 0x01) << 7 | partial_[5]) - 127.5) / 127.5 * 1000.0;
      out.push_back(e);
      break;
  }
  partial_.clear();
}

}  // namespace minder::hw::servo
