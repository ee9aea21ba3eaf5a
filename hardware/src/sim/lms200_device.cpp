#include <cmath>
#include <string_view>
#include <variant>

#include <minder/hardware/sim/laser_devices.hpp>

namespace minder::hw::sim {

void Lms200Device::on_replug() {
  // Power-up state: variant 180°/0.5°, no continuous output.
  state_.streaming = false;
  angle_ = 180;
  resolution_ = 50;
  framer_ = lms200::Framer{};
}

void Lms200Device::answer(Bytes& out, const Bytes& payload) {
  out.push_back(lms200::kAck);
  const auto t = lms200::telegram(lms200::kReplyAddress, payload);
  out.insert(out.end(), t.begin(), t.end());
}

Bytes Lms200Device::measurement() {
  const std::size_t n = static_cast<std::size_t>(angle_) * 100 / resolution_ + 1;
  std::vector<std::uint16_t> mm(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double bearing = -angle_ / 2.0 + static_cast<double>(i) * resolution_ / 100.0;
    const auto r = params_.range ? params_.range(bearing) : std::nullopt;
    // No echo is reported as the 0x1FFF code; the range field holds 13 bits of mm.
    mm[i] = r && *r > 0 && *r < 8.0 ? static_cast<std::uint16_t>(std::lround(*r * 1000.0)) : 0x1FFF;
  }
  ++state_.scans_sent;
  return lms200::encode_measurement(mm);
}

void Lms200Device::request(const Bytes& p, Bytes& out) {
  ++state_.commands;
  const std::uint8_t code = p[0];
  if (code == 0x3A && p.size() == 1) {
    // BA, the ASCII type string, status.
    constexpr std::string_view kType = "\xBALMS200;30106;V02.10 \x10";
    return answer(out, Bytes(kType.begin(), kType.end()));
  }
  if (code == 0x3B && p.size() == 5) {
    const std::uint16_t angle = static_cast<std::uint16_t>(p[1] | (p[2] << 8));
    const std::uint16_t res = static_cast<std::uint16_t>(p[3] | (p[4] << 8));
    const bool ok = (angle == 100 && (res == 25 || res == 50 || res == 100)) ||
                    (angle == 180 && (res == 50 || res == 100));
    if (ok) {
      angle_ = angle;
      resolution_ = res;
    }
    return answer(out, {0xBB, static_cast<std::uint8_t>(ok ? 1 : 0), p[1], p[2], p[3], p[4], 0x10});
  }
  if (code == 0x20 && p.size() >= 2) {
    if (p[1] == lms200::kModeContinuous) state_.streaming = true;
    if (p[1] == lms200::kModeOnRequest) state_.streaming = false;
    return answer(out, {0xA0, 0x00, 0x10});
  }
  if (code == 0x30 && p.size() == 2 && p[1] == 0x01) return answer(out, measurement());
  if (code == 0x31 && p.size() == 1) return answer(out, {0xB1, 0x10});
  if (code == 0x10 && p.size() == 1) {
    on_replug();
    return answer(out, {0x91, 0x10});
  }
  ++state_.bad_commands;
  out.push_back(lms200::kNak);
}

void Lms200Device::receive(ByteView in, SimTime now, Bytes& out) {
  advance(now, out);
  // Like the device's receiver, a pause in the middle of a telegram abandons it, so a bogus
  // header in line noise cannot swallow the next real request.
  if (now - last_rx_ > kTelegramTimeout) framer_ = lms200::Framer{};
  last_rx_ = now;
  for (const auto& e : framer_.feed(in)) {
    const auto* t = std::get_if<lms200::Telegram>(&e);
    if (t && t->address == lms200::kHostAddress && !t->payload.empty()) {
      request(t->payload, out);
      if (state_.streaming) next_ = now + params_.scan_period;
    }
  }
}

void Lms200Device::advance(SimTime now, Bytes& out) {
  if (!state_.streaming || now < next_) return;
  next_ = now + params_.scan_period;
  const auto t = lms200::telegram(lms200::kReplyAddress, measurement());
  out.insert(out.end(), t.begin(), t.end());
}

}  // namespace minder::hw::sim
