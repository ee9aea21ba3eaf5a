// Sony VISCA (EVI-D30, FCB-EX480C) packets: pure encoders for the commands the driver sends,
// a reply classifier, and a stream framer. No I/O. Packets are `header message… FF`, 3..16 bytes;
// multi-byte values travel as nibbles (`0p 0q 0r 0s`, big-endian, two's complement when signed).
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <minder/hardware/codec/bytes.hpp>

namespace minder::hw::visca {

inline constexpr std::uint8_t kTerminator = 0xFF;
inline constexpr std::size_t kMinPacket = 3;
inline constexpr std::size_t kMaxPacket = 16;
inline constexpr std::uint8_t kBroadcast = 0x88;

enum class PanDir : std::uint8_t { left = 0x01, right = 0x02, stop = 0x03 };
enum class TiltDir : std::uint8_t { up = 0x01, down = 0x02, stop = 0x03 };

// Header byte for controller (address 0) → camera `address` (1..7).
[[nodiscard]] std::uint8_t header_to(unsigned address);
// Header byte a camera at `address` uses for its replies (camera 1 → 0x90).
[[nodiscard]] std::uint8_t reply_header(unsigned address);

// Appends the low `count` nibbles of `value`, most significant first.
void put_nibbles(Bytes& out, std::uint16_t value, int count = 4);
// Reads `count` nibble bytes; nullopt when a byte has high bits set (not a nibble).
[[nodiscard]] std::optional<std::uint16_t> get_nibbles(ByteView in, int count = 4);

[[nodiscard]] Bytes address_set();            // 88 30 01 FF
[[nodiscard]] Bytes if_clear_broadcast();     // 88 01 00 01 FF
[[nodiscard]] Bytes if_clear(unsigned address);  // 8x 01 00 01 FF, answered by z0 50 FF
[[nodiscard]] Bytes cancel(unsigned address, unsigned socket);
[[nodiscard]] Bytes pan_tilt_drive(unsigned address, std::uint8_t pan_speed, std::uint8_t tilt_speed,
                                   PanDir pan, TiltDir tilt);
[[nodiscard]] Bytes absolute_position(unsigned address, std::uint8_t pan_speed, std::uint8_t tilt_speed,
                                      std::int16_t pan, std::int16_t tilt);
[[nodiscard]] Bytes home(unsigned address);
[[nodiscard]] Bytes zoom_stop(unsigned address);
[[nodiscard]] Bytes zoom_direct(unsigned address, std::uint16_t position);
[[nodiscard]] Bytes pan_tilt_pos_inquiry(unsigned address);
[[nodiscard]] Bytes zoom_pos_inquiry(unsigned address);

enum class ReplyKind {
  ack,             // z0 4y FF
  completion,      // z0 5y FF (socket 0 = inquiry answer, data in `data`)
  error,           // z0 6y ee FF
  network_change,  // z0 38 FF
  address_set,     // 88 30 0n FF
  if_clear,        // 88 01 00 01 FF echoed through the chain
};

struct Reply {
  ReplyKind kind = ReplyKind::ack;
  unsigned sender = 0;        // camera address (header >> 4) - 8; 0 for broadcast echoes
  unsigned socket = 0;        // 0 for inquiries and socket-less errors
  std::uint8_t error = 0;     // for ReplyKind::error: 01 length, 02 syntax, 03 full, 04 cancelled, 05 no socket, 41 not executable
  Bytes data;                 // completion payload (between `z0 5y` and FF)
};

// Classifies one framed packet (terminator included). nullopt = not a reply the protocol defines.
[[nodiscard]] std::optional<Reply> parse_reply(ByteView packet);

[[nodiscard]] const char* error_name(std::uint8_t code);

// Cuts a byte stream into packets. Bytes before a header (bit 7 set) are discarded, as are
// packets longer than kMaxPacket and ones shorter than kMinPacket; `discarded()` counts them.
class Framer {
 public:
  std::vector<Bytes> feed(ByteView bytes);
  [[nodiscard]] std::uint64_t discarded() const { return discarded_; }

 private:
  Bytes partial_;
  std::uint64_t discarded_ = 0;
};

}  // namespace minder::hw::visca
