#include <minder/hardware/codec/visca.hpp>

namespace minder::hw::visca {

std::uint8_t header_to(unsigned address) { return static_cast<std::uint8_t>(0x80 | (address & 0x07)); }

std::uint8_t reply_header(unsigned address) {
  return static_cast<std::uint8_t>(0x80 | (((address + 8) & 0x0F) << 4));
}

void put_nibbles(Bytes& out, std::uint16_t value, int count) {
  for (int i = count - 1; i >= 0; --i) out.push_back(static_cast<std::uint8_t>((value >> (4 * i)) & 0x0F));
}

std::optional<std::uint16_t> get_nibbles(ByteView in, int count) {
  if (in.size() < static_cast<std::size_t>(count)) return std::nullopt;
  std::uint16_t v = 0;
  for (int i = 0; i < count; ++i) {
    if (in[static_cast<std::size_t>(i)] > 0x0F) return std::nullopt;
    v = static_cast<std::uint16_t>((v << 4) | in[static_cast<std::size_t>(i)]);
  }
  return v;
}

Bytes address_set() { return {kBroadcast, 0x30, 0x01, kTerminator}; }
Bytes if_clear_broadcast() { return {kBroadcast, 0x01, 0x00, 0x01, kTerminator}; }
Bytes if_clear(unsigned address) { return {header_to(address), 0x01, 0x00, 0x01, kTerminator}; }

Bytes cancel(unsigned address, unsigned socket) {
  return {header_to(address), static_cast<std::uint8_t>(0x20 | (socket & 0x0F)), kTerminator};
}

Bytes pan_tilt_drive(unsigned address, std::uint8_t pan_speed, std::uint8_t tilt_speed, PanDir pan,
                     TiltDir tilt) {
  return {header_to(address), 0x01, 0x06, 0x01, pan_speed, tilt_speed,
          static_cast<std::uint8_t>(pan), static_cast<std::uint8_t>(tilt), kTerminator};
}

Bytes absolute_position(unsigned address, std::uint8_t pan_speed, std::uint8_t tilt_speed, std::int16_t pan,
                        std::int16_t tilt) {
  Bytes b{header_to(address), 0x01, 0x06, 0x02, pan_speed, tilt_speed};
  put_nibbles(b, static_cast<std::uint16_t>(pan));
  put_nibbles(b, static_cast<std::uint16_t>(tilt));
  b.push_back(kTerminator);
  return b;
}

Bytes home(unsigned address) { return {header_to(address), 0x01, 0x06, 0x04, kTerminator}; }
Bytes zoom_stop(unsigned address) { return {header_to(address), 0x01, 0x04, 0x07, 0x00, kTerminator}; }

Bytes zoom_direct(unsigned address, std::uint16_t position) {
  Bytes b{header_to(address), 0x01, 0x04, 0x47};
  put_nibbles(b, position);
  b.push_back(kTerminator);
  return b;
}

Bytes pan_tilt_pos_inquiry(unsigned address) { return {header_to(address), 0x09, 0x06, 0x12, kTerminator}; }
Bytes zoom_pos_inquiry(unsigned address) { return {header_to(address), 0x09, 0x04, 0x47, kTerminator}; }

std::optional<Reply> parse_reply(ByteView p) {
  if (p.size() < kMinPacket || p.size() > kMaxPacket || p.back() != kTerminator) return std::nullopt;
  Reply r;
  if (p[0] == kBroadcast) {
    if (p.size() == 4 && p[1] == 0x30) {
      r.kind = ReplyKind::address_set;
      r.data = {p[2]};
      return r;
    }
    if (p.size() == 5 && p[1] == 0x01 && p[2] == 0x00 && p[3] == 0x01) {
      r.kind = ReplyKind::if_clear;
      return r;
    }
    return std::nullopt;
  }
  // Camera replies: 1sss 0000 with sss = address + 8 in the high nibble's low 3 bits.
  if ((p[0] & 0x8F) != 0x80 || (p[0] >> 4) < 0x09) return std::nullopt;
  r.sender = (p[0] >> 4) - 8;
  const std::uint8_t type = p[1] >> 4;
  r.socket = p[1] & 0x0F;
  if (p[1] == 0x38 && p.size() == 3) {
    r.kind = ReplyKind::network_change;
    return r;
  }
  switch (type) {
    case 0x4:
      if (p.size() != 3) return std::nullopt;
      r.kind = ReplyKind::ack;
      return r;
    case 0x5:
      r.kind = ReplyKind::completion;
      r.data.assign(p.begin() + 2, p.end() - 1);
      return r;
    case 0x6:
      if (p.size() != 4) return std::nullopt;
      r.kind = ReplyKind::error;
      r.error = p[2];
      return r;
    default: return std::nullopt;
  }
}

const char* error_name(std::uint8_t code) {
  switch (code) {
    case 0x01: return "message length error";
    case 0x02: return "syntax error";
    case 0x03: return "command buffer full";
    case 0x04: return "command cancelled";
    case 0x05: return "no socket";
    case 0x41: return "command not executable";
    default: return "unknown error";
  }
}

std::vector<Bytes> Framer::feed(ByteView bytes) {
  std::vector<Bytes> out;
  for (const std::uint8_t b : bytes) {
    if (partial_.empty()) {
      // A packet starts at a header byte; anything else between packets is line noise.
      if ((b & 0x80) == 0 || b == kTerminator) {
        ++discarded_;
        continue;
      }
      partial_.push_back(b);
      continue;
    }
    partial_.push_back(b);
    if (b == kTerminator) {
      if (partial_.size() < kMinPacket) {
        discarded_ += partial_.size();
      } else {
        out.push_back(std::move(partial_));
      }
      partial_.clear();
    } else if (partial_.size() >= kMaxPacket) {
      // Oversized: drop everything up to the next terminator by resynchronising on headers.
      discarded_ += partial_.size();
      partial_.clear();
    }
  }
  return out;
}

}  // namespace minder::hw::visca
