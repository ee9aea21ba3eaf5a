#include <minder/hardware/codec/rflex.hpp>

namespace minder::hw::rflex {
namespace {

constexpr std::size_t kMaxBody = 4 + 255 + 1;

void put_u32(Bytes& b, std::uint32_t v) {
  for (int s = 24; s >= 0; s -= 8) b.push_back(static_cast<std::uint8_t>(v >> s));
}
void put_u16(Bytes& b, std::uint16_t v) {
  b.push_back(static_cast<std::uint8_t>(v >> 8));
  b.push_back(static_cast<std::uint8_t>(v & 0xFF));
}
std::uint32_t get_u32(const Bytes& b, std::size_t at) {
  return (std::uint32_t{b[at]} << 24) | (std::uint32_t{b[at + 1]} << 16) | (std::uint32_t{b[at + 2]} << 8) |
         b[at + 3];
}

}  // namespace

Bytes encode(const Packet& p) {
  Bytes body{p.port, p.id, p.opcode, static_cast<std::uint8_t>(p.data.size())};
  body.insert(body.end(), p.data.begin(), p.data.end());
  std::uint8_t crc = 0;
  for (const auto b : body) crc ^= b;
  body.push_back(crc);
  Bytes wire{kEsc, kStx};
  for (const auto b : body) {
    wire.push_back(b);
    if (b == kEsc) wire.push_back(0x00);
  }
  wire.push_back(kEsc);
  wire.push_back(kEtx);
  return wire;
}

Packet sonar_run(bool on) {
  Packet p{kPortSonar, 4, kSonarRun, {}};
  put_u32(p.data, on ? 30000 : 0);
  put_u32(p.data, 0);
  put_u32(p.data, 0);
  p.data.push_back(on ? 2 : 0);
  return p;
}

std::optional<SonarReport> parse_sonar_report(const Packet& p) {
  if (p.port != kPortSonar || p.opcode != kSonarReport || p.data.size() < 8) return std::nullopt;
  if ((p.data.size() - 8) % 3 != 0) return std::nullopt;
  SonarReport r;
  r.retval = get_u32(p.data, 0);
  r.timestamp = get_u32(p.data, 4);
  for (std::size_t at = 8; at + 3 <= p.data.size(); at += 3)
    r.readings.push_back({p.data[at], static_cast<std::uint16_t>((p.data[at + 1] << 8) | p.data[at + 2])});
  return r;
}

Packet sonar_report(const SonarReport& r) {
  Packet p{kPortSonar, 0, kSonarReport, {}};
  put_u32(p.data, r.retval);
  put_u32(p.data, r.timestamp);
  for (const auto& s : r.readings) {
    p.data.push_back(s.sonar);
    put_u16(p.data, s.range);
  }
  return p;
}

std::vector<Packet> Framer::feed(ByteView bytes) {
  std::vector<Packet> out;
  for (const std::uint8_t b : bytes) {
    if (escape_) {
      escape_ = false;
      if (b == kStx) {
        // A start inside a packet means the previous one was cut short.
        discarded_ += body_.size();
        body_.clear();
        in_packet_ = true;
      } else if (!in_packet_) {
        discarded_ += 2;
      } else if (b == kEtx) {
        finish(out);
      } else if (b == 0x00) {
        body_.push_back(kEsc);
      } else if (b != 0x01) {
        discarded_ += body_.size() + 2;
        body_.clear();
        in_packet_ = false;
      }
    } else if (b == kEsc) {
      escape_ = true;
    } else if (in_packet_) {
      body_.push_back(b);
    } else {
      ++discarded_;
    }
    if (body_.size() > kMaxBody) {
      discarded_ += body_.size();
      body_.clear();
      in_packet_ = false;
    }
  }
  return out;
}

void Framer::finish(std::vector<Packet>& out) {
  in_packet_ = false;
  Bytes body = std::move(body_);
  body_.clear();
  if (body.size() < 5 || body[3] != body.size() - 5) {
    discarded_ += body.size() + 4;
    return;
  }
  std::uint8_t crc = 0;
  for (std::size_t i = 0; i + 1 < body.size(); ++i) crc ^= body[i];
  if (crc != body.back()) {
    discarded_ += body.size() + 4;
    return;
  }
  out.push_back({body[0], body[1], body[2], Bytes(body.begin() + 4, body.end() - 1)});
}

}  // namespace minder::hw::rflex
