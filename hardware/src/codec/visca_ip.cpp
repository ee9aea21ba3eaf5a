#include <minder/hardware/codec/visca_ip.hpp>

#include <algorithm>

namespace minder::hw::visca_ip {
namespace {

bool known(std::uint16_t t) {
  switch (static_cast<PayloadType>(t)) {
    case PayloadType::visca_command:
    case PayloadType::visca_inquiry:
    case PayloadType::visca_reply:
    case PayloadType::device_setting:
    case PayloadType::control_command:
    case PayloadType::control_reply: return true;
  }
  return false;
}

}  // namespace

const char* to_string(PayloadType t) {
  switch (t) {
    case PayloadType::visca_command: return "VISCA command";
    case PayloadType::visca_inquiry: return "VISCA inquiry";
    case PayloadType::visca_reply: return "VISCA reply";
    case PayloadType::device_setting: return "VISCA device setting command";
    case PayloadType::control_command: return "control command";
    case PayloadType::control_reply: return "control reply";
  }
  return "unknown";
}

Bytes encode(const Message& m) {
  const auto type = static_cast<std::uint16_t>(m.type);
  const auto length = static_cast<std::uint16_t>(m.payload.size());
  // Sized once and filled in place (GCC 12 misreads an insert after an initializer list at -O2).
  Bytes out(kHeaderSize + m.payload.size());
  out[0] = static_cast<std::uint8_t>(type >> 8);
  out[1] = static_cast<std::uint8_t>(type);
  out[2] = static_cast<std::uint8_t>(length >> 8);
  out[3] = static_cast<std::uint8_t>(length);
  for (int i = 0; i < 4; ++i) out[4 + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(m.sequence >> (24 - 8 * i));
  std::copy(m.payload.begin(), m.payload.end(), out.begin() + kHeaderSize);
  return out;
}

std::optional<Message> decode(ByteView d) {
  if (d.size() < kHeaderSize) return std::nullopt;
  const auto type = static_cast<std::uint16_t>((d[0] << 8) | d[1]);
  const auto length = static_cast<std::size_t>((d[2] << 8) | d[3]);
  if (!known(type) || length < 1 || length > kMaxPayload || d.size() != kHeaderSize + length) return std::nullopt;
  Message m;
  m.type = static_cast<PayloadType>(type);
  m.sequence = (static_cast<std::uint32_t>(d[4]) << 24) | (static_cast<std::uint32_t>(d[5]) << 16) |
               (static_cast<std::uint32_t>(d[6]) << 8) | static_cast<std::uint32_t>(d[7]);
  m.payload.assign(d.begin() + kHeaderSize, d.end());
  return m;
}

PayloadType request_type(ByteView p) {
  return p.size() >= 2 && p[1] == 0x09 ? PayloadType::visca_inquiry : PayloadType::visca_command;
}

Message reset(std::uint32_t sequence) { return {PayloadType::control_command, sequence, {kReset}}; }
Message reset_ack(std::uint32_t sequence) { return {PayloadType::control_reply, sequence, {kResetAck}}; }

Message control_error(std::uint32_t sequence, ControlError e) {
  return {PayloadType::control_command, sequence, {kError, static_cast<std::uint8_t>(e)}};
}

std::optional<ControlError> control_error_of(const Message& m) {
  if (m.type != PayloadType::control_command || m.payload.size() != 2 || m.payload[0] != kError) return std::nullopt;
  const auto e = static_cast<ControlError>(m.payload[1]);
  if (e != ControlError::sequence && e != ControlError::message) return std::nullopt;
  return e;
}

}  // namespace minder::hw::visca_ip
