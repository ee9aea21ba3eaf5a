// Sony VISCA over IP framing: every UDP datagram is an 8-byte header — payload type (2 bytes),
// payload length (2 bytes), sequence number (4 bytes), all big-endian — followed by 1..16 payload
// bytes (one VISCA packet, or a control message). Pure bytes ↔ message functions; no I/O.
#pragma once

#include <cstdint>
#include <optional>

#include <minder/hardware/codec/bytes.hpp>

namespace minder::hw::visca_ip {

inline constexpr std::uint16_t kDefaultPort = 52381;
inline constexpr std::size_t kHeaderSize = 8;
inline constexpr std::size_t kMaxPayload = 16;

enum class PayloadType : std::uint16_t {
  visca_command = 0x0100,   // controller → camera, answered by ACK then completion (or an error)
  visca_inquiry = 0x0110,   // controller → camera, answered by one reply
  visca_reply = 0x0111,     // camera → controller: ACK, completion, inquiry answer or error
  device_setting = 0x0120,  // controller → camera: VISCA device setting command
  control_command = 0x0200, // RESET from the controller; ERROR 0F yy from the camera
  control_reply = 0x0201,   // the camera's ACK (01) to RESET
};

[[nodiscard]] const char* to_string(PayloadType t);

struct Message {
  PayloadType type = PayloadType::visca_command;
  std::uint32_t sequence = 0;
  Bytes payload;
  bool operator==(const Message&) const = default;
};

// Control payloads.
inline constexpr std::uint8_t kReset = 0x01;     // control command: sequence number back to 0
inline constexpr std::uint8_t kResetAck = 0x01;  // control reply to RESET
inline constexpr std::uint8_t kError = 0x0F;     // control command from the camera: 0F yy
enum class ControlError : std::uint8_t {
  sequence = 0x01,  // the sequence number is not the one the camera expects (e.g. a retransmission
                    // of a message it already performed)
  message = 0x02,   // the message (payload type) is not acceptable
};

// Precondition: 1 <= payload.size() <= kMaxPayload (a VISCA packet or a control payload always is).
[[nodiscard]] Bytes encode(const Message& m);
// nullopt: shorter than the header, an unknown payload type, a length field outside 1..16, or a
// length field that disagrees with the datagram's size.
[[nodiscard]] std::optional<Message> decode(ByteView datagram);

// The payload type a controller sends a VISCA packet under: inquiry for `8x 09 …`, command otherwise.
[[nodiscard]] PayloadType request_type(ByteView visca_packet);

[[nodiscard]] Message reset(std::uint32_t sequence);
[[nodiscard]] Message reset_ack(std::uint32_t sequence);
[[nodiscard]] Message control_error(std::uint32_t sequence, ControlError e);
// The ControlError a control command carries, if it is one.
[[nodiscard]] std::optional<ControlError> control_error_of(const Message& m);

}  // namespace minder::hw::visca_ip
