// RWI rFLEX (Magellan Pro) packets: `1B 02 PORT ID OPCODE LEN DATA… CRC 1B 03`, CRC = XOR of
// PORT..last DATA byte, multi-byte data big-endian. On the wire a body byte 1B is stuffed as `1B 00`
// and `1B 01` is filler. Pure; no I/O.
#pragma once

#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include <minder/hardware/codec/bytes.hpp>

namespace minder::hw::rflex {

inline constexpr std::uint8_t kEsc = 0x1B;
inline constexpr std::uint8_t kStx = 0x02;
inline constexpr std::uint8_t kEtx = 0x03;

inline constexpr std::uint8_t kPortSys = 1;
inline constexpr std::uint8_t kPortMot = 2;
inline constexpr std::uint8_t kPortSonar = 4;
inline constexpr std::uint8_t kSonarRun = 0;
inline constexpr std::uint8_t kSonarReport = 2;
inline constexpr std::uint8_t kSysStatus = 1;

struct Packet {
  std::uint8_t port = 0;
  std::uint8_t id = 0;
  std::uint8_t opcode = 0;
  Bytes data;
};

// The stuffed wire bytes of `p`.
[[nodiscard]] Bytes encode(const Packet& p);

// Sonar run on (echo 30000, ping 0, set 0, val 2) or off (all 0).
[[nodiscard]] Packet sonar_run(bool on);

struct SonarReading {
  std::uint8_t sonar = 0;    // raw index = bank · 16 + transducer
  std::uint16_t range = 0;   // raw counts
};
struct SonarReport {
  std::uint32_t retval = 0;
  std::uint32_t timestamp = 0;
  std::vector<SonarReading> readings;
};
[[nodiscard]] std::optional<SonarReport> parse_sonar_report(const Packet& p);
[[nodiscard]] Packet sonar_report(const SonarReport& r);

// Byte scanner: waits for `1B 02`, unstuffs, ends at `1B 03`, checks LEN and CRC. Garbage,
// oversized bodies (> 4 + 255 + 1) and bad CRCs are discarded and counted.
class Framer {
 public:
  std::vector<Packet> feed(ByteView bytes);
  [[nodiscard]] std::uint64_t discarded() const { return discarded_; }

 private:
  void finish(std::vector<Packet>& out);
  bool in_packet_ = false;
  bool escape_ = false;
  Bytes body_;
  std::uint64_t discarded_ = 0;
};

}  // namespace minder::hw::rflex
