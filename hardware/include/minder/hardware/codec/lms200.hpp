// SICK LMS200 telegrams: `02 ADR LEN_L LEN_H CMD DATA… [STATUS] CRC_L CRC_H` (little-endian),
// SICK's CRC16, the request builders the driver needs, the `B0` measured-values payload and a
// stream framer that also reports the single-byte ACK (06) / NAK (15). Pure; no I/O.
#pragma once

#include <cstdint>
#include <optional>
#include <variant>
#include <vector>

#include <minder/hardware/codec/bytes.hpp>

namespace minder::hw::lms200 {

inline constexpr std::uint8_t kStx = 0x02;
inline constexpr std::uint8_t kAck = 0x06;
inline constexpr std::uint8_t kNak = 0x15;
inline constexpr std::uint8_t kHostAddress = 0x00;
inline constexpr std::uint8_t kReplyAddress = 0x80;
inline constexpr std::size_t kMaxPayload = 812;  // largest LMS2xx telegram body

[[nodiscard]] std::uint16_t crc16(ByteView bytes);
[[nodiscard]] Bytes telegram(std::uint8_t address, ByteView payload);

[[nodiscard]] Bytes request_scan();                     // 30 01
[[nodiscard]] Bytes set_mode(std::uint8_t mode);        // 20 mm (24 continuous, 25 on request)
[[nodiscard]] Bytes set_variant(std::uint16_t angle_deg, std::uint16_t resolution_centideg);  // 3B
[[nodiscard]] Bytes type_request();                     // 3A

inline constexpr std::uint8_t kModeContinuous = 0x24;
inline constexpr std::uint8_t kModeOnRequest = 0x25;

struct Telegram {
  std::uint8_t address = 0;
  Bytes payload;  // CMD … [STATUS]
};
struct Ack {};
struct Nak {};
using Event = std::variant<Telegram, Ack, Nak>;

struct Scan {
  std::vector<std::optional<float>> ranges_m;  // in device order (right → left); nullopt = no echo
};

// Decodes a `B0` payload (values count in bits 0–9, units in bits 14–15: 00 cm, 01 mm;
// range in bits 0–12 of each value; values ≥ 0x1FF7 are no-echo/dazzle codes).
[[nodiscard]] std::optional<Scan> decode_measurement(ByteView payload);
// The `B0` payload a device sends for `ranges_mm` (units mm), status byte 0x10.
[[nodiscard]] Bytes encode_measurement(const std::vector<std::uint16_t>& ranges_mm);

// Byte scanner: outside a telegram 06/15 are events and other bytes garbage; a telegram with an
// oversized LEN or a bad CRC is dropped and scanning resumes one byte after its STX.
class Framer {
 public:
  std::vector<Event> feed(ByteView bytes);
  [[nodiscard]] std::uint64_t discarded() const { return discarded_; }

 private:
  void scan(std::vector<Event>& out);
  Bytes buf_;
  std::uint64_t discarded_ = 0;
};

}  // namespace minder::hw::lms200
