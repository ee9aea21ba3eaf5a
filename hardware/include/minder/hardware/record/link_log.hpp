// The byte log of one serial link in a recording: every chunk that crossed the link, in order, with
// its direction and time. Format "minder link log" version 1 (little-endian, documented in docs/recording.md):
//
//   header  8 bytes "MINDLINK", u16 version (1), u16 n, n bytes device name (UTF-8)
//   record  u8 direction (0 = host→device, 1 = device→host), u64 t_ns (since the recording
//           started), u32 length (1 … kMaxChunk), length bytes
//
// LinkLogWriter is thread-safe (ports of one link may be reopened on another strand after a
// reconnect); each record is written with one call and flushed, so a killed recorder leaves at most
// one torn record at the end. read_link_log() throws RecordingError naming the file and the byte
// offset of the first bad or truncated record; with TornTail::drop (the log of a recorder that was
// killed) a record cut short by the end of the file is left out instead, every other fault still
// throws.
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

namespace minder::hw {

inline constexpr std::uint16_t kLinkLogVersion = 1;
inline constexpr std::uint32_t kMaxChunk = 1u << 20;

// A recording that cannot be read: `file` and `offset` say where.
class RecordingError : public std::runtime_error {
 public:
  RecordingError(std::filesystem::path file, std::uint64_t offset, const std::string& what);
  [[nodiscard]] const std::filesystem::path& file() const { return file_; }
  [[nodiscard]] std::uint64_t offset() const { return offset_; }

 private:
  std::filesystem::path file_;
  std::uint64_t offset_;
};

enum class Direction : std::uint8_t { to_device = 0, from_device = 1 };

struct LinkChunk {
  Direction direction = Direction::to_device;
  std::int64_t t_ns = 0;
  std::vector<std::uint8_t> bytes;
};

struct LinkLog {
  std::string device;
  std::vector<LinkChunk> chunks;
};

// Nanoseconds since the recording started; injected so tests and replays control time.
using RecordClock = std::function<std::int64_t()>;

class LinkLogWriter {
 public:
  // Creates (truncates) `file` and writes the header. Throws std::runtime_error naming the file.
  LinkLogWriter(std::filesystem::path file, std::string device, RecordClock clock);
  void append(Direction direction, const void* data, std::size_t size);
  [[nodiscard]] std::uint64_t bytes(Direction direction) const;

 private:
  std::filesystem::path file_;
  RecordClock clock_;
  mutable std::mutex mu_;
  std::ofstream out_;
  std::uint64_t to_device_ = 0, from_device_ = 0;
};

enum class TornTail { error, drop };
[[nodiscard]] LinkLog read_link_log(const std::filesystem::path& file, TornTail torn_tail = TornTail::error);

}  // namespace minder::hw
