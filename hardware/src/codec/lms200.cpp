#include <minder/hardware/codec/lms200.hpp>

namespace minder::hw::lms200 {

std::uint16_t crc16(ByteView bytes) {
  std::uint16_t crc = 0;
  std::uint8_t prev = 0;
  std::uint8_t cur = 0;
  for (const std::uint8_t b : bytes) {
    prev = cur;
    cur = b;
    if (crc & 0x8000)
      crc = static_cast<std::uint16_t>(((crc & 0x7FFF) << 1) ^ 0x8005);
    else
      crc = static_cast<std::uint16_t>(crc << 1);
    crc ^= static_cast<std::uint16_t>(cur | (prev << 8));
  }
  return crc;
}

Bytes telegram(std::uint8_t address, ByteView payload) {
  Bytes t;
  t.reserve(payload.size() + 6);
  t.push_back(kStx);
  t.push_back(address);
  t.push_back(static_cast<std::uint8_t>(payload.size() & 0xFF));
  t.push_back(static_cast<std::uint8_t>(payload.size() >> 8));
  for (const auto b : payload) t.push_back(b);
  const std::uint16_t crc = crc16(t);
  t.push_back(static_cast<std::uint8_t>(crc & 0xFF));
  t.push_back(static_cast<std::uint8_t>(crc >> 8));
  return t;
}

Bytes request_scan() {
  const Bytes p{0x30, 0x01};
  return telegram(kHostAddress, p);
}

Bytes set_mode(std::uint8_t mode) {
  const Bytes p{0x20, mode};
  return telegram(kHostAddress, p);
}

Bytes set_variant(std::uint16_t angle_deg, std::uint16_t resolution_centideg) {
  const Bytes p{0x3B, static_cast<std::uint8_t>(angle_deg & 0xFF), static_cast<std::uint8_t>(angle_deg >> 8),
                static_cast<std::uint8_t>(resolution_centideg & 0xFF),
                static_cast<std::uint8_t>(resolution_centideg >> 8)};
  return telegram(kHostAddress, p);
}

Bytes type_request() {
  const Bytes p{0x3A};
  return telegram(kHostAddress, p);
}

std::optional<Scan> decode_measurement(ByteView p) {
  if (p.size() < 3 || p[0] != 0xB0) return std::nullopt;
  const unsigned word = p[1] | (p[2] << 8);
  const std::size_t count = word & 0x3FF;
  const unsigned units = (word >> 14) & 0x3;
  // B0, count word, values, status byte.
  if (p.size() != 3 + 2 * count + 1) return std::nullopt;
  const float scale = units == 1 ? 0.001F : 0.01F;
  Scan s;
  s.ranges_m.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    const unsigned v = (p[3 + 2 * i] | (p[4 + 2 * i] << 8)) & 0x1FFF;
    if (v == 0 || v >= 0x1FF7)
      s.ranges_m.emplace_back(std::nullopt);
    else
      s.ranges_m.emplace_back(static_cast<float>(v) * scale);
  }
  return s;
}

Bytes encode_measurement(const std::vector<std::uint16_t>& ranges_mm) {
  const unsigned word = static_cast<unsigned>(ranges_mm.size() & 0x3FF) | (1U << 14);
  Bytes p{0xB0, static_cast<std::uint8_t>(word & 0xFF), static_cast<std::uint8_t>(word >> 8)};
  for (const auto v : ranges_mm) {
    const unsigned r = v & 0x1FFF;
    p.push_back(static_cast<std::uint8_t>(r & 0xFF));
    p.push_back(static_cast<std::uint8_t>(r >> 8));
  }
  p.push_back(0x10);
  return p;
}

std::vector<Event> Framer::feed(ByteView bytes) {
  std::vector<Event> out;
  buf_.insert(buf_.end(), bytes.begin(), bytes.end());
  scan(out);
  return out;
}

void Framer::scan(std::vector<Event>& out) {
  std::size_t i = 0;
  while (i < buf_.size()) {
    const std::uint8_t b = buf_[i];
    if (b != kStx) {
      if (b == kAck)
        out.emplace_back(Ack{});
      else if (b == kNak)
        out.emplace_back(Nak{});
      else
        ++discarded_;
      ++i;
      continue;
    }
    if (buf_.size() - i < 4) break;
    const std::size_t len = buf_[i + 2] | (buf_[i + 3] << 8);
    if (len == 0 || len > kMaxPayload) {
      ++discarded_;
      ++i;
      continue;
    }
    const std::size_t total = 4 + len + 2;
    if (buf_.size() - i < total) break;
    const ByteView frame(buf_.data() + i, total);
    const std::uint16_t crc = static_cast<std::uint16_t>(frame[total - 2] | (frame[total - 1] << 8));
    if (crc16(frame.first(total - 2)) != crc) {
      ++discarded_;
      ++i;
      continue;
    }
    Telegram t;
    t.address = frame[1];
    t.payload.assign(frame.begin() + 4, frame.end() - 2);
    out.emplace_back(std::move(t));
    i += total;
  }
  buf_.erase(buf_.begin(), buf_.begin() + static_cast<std::ptrdiff_t>(i));
}

}  // namespace minder::hw::lms200
