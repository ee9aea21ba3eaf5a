#include <minder/hardware/record/link_log.hpp>

#include <array>
#include <cstring>
#include <iterator>
#include <optional>

namespace minder::hw {
namespace {

constexpr std::array<char, 8> kMagic{'M', 'I', 'N', 'D', 'L', 'I', 'N', 'K'};

template <class T>
void put(std::string& out, T v) {
  for (std::size_t i = 0; i < sizeof(T); ++i) out.push_back(static_cast<char>((static_cast<std::uint64_t>(v) >> (8 * i)) & 0xFF));
}

// Reads little-endian values out of a byte buffer, throwing at the record's offset when short.
class Cursor {
 public:
  Cursor(const std::filesystem::path& file, const std::vector<std::uint8_t>& data) : file_(file), data_(data) {}
  [[nodiscard]] bool done() const { return at_ == data_.size(); }
  [[nodiscard]] std::uint64_t at() const { return at_; }
  [[nodiscard]] std::uint64_t left() const { return data_.size() - at_; }
  // The u32 at `offset` bytes ahead, if the data reaches that far (no bounds error).
  [[nodiscard]] std::optional<std::uint32_t> peek_u32(std::size_t offset) const {
    if (left() < offset + 4) return std::nullopt;
    std::uint32_t v = 0;
    for (std::size_t i = 0; i < 4; ++i) v |= static_cast<std::uint32_t>(data_[at_ + offset + i]) << (8 * i);
    return v;
  }
  template <class T>
  T get(std::uint64_t record, const char* what) {
    need(sizeof(T), record, what);
    std::uint64_t v = 0;
    for (std::size_t i = 0; i < sizeof(T); ++i) v |= static_cast<std::uint64_t>(data_[at_ + i]) << (8 * i);
    at_ += sizeof(T);
    return static_cast<T>(v);
  }
  std::vector<std::uint8_t> bytes(std::size_t n, std::uint64_t record, const char* what) {
    need(n, record, what);
    std::vector<std::uint8_t> out(data_.begin() + static_cast<std::ptrdiff_t>(at_),
                                  data_.begin() + static_cast<std::ptrdiff_t>(at_ + n));
    at_ += n;
    return out;
  }

 private:
  void need(std::size_t n, std::uint64_t record, const char* what) const {
    if (data_.size() - at_ < n)
      throw RecordingError(file_, record,
                           std::string("truncated ") + what + ": needs " + std::to_string(n) + " bytes, " +
                               std::to_string(data_.size() - at_) + " left");
  }
  const std::filesystem::path& file_;
  const std::vector<std::uint8_t>& data_;
  std::uint64_t at_ = 0;
};

}  // namespace

RecordingError::RecordingError(std::filesystem::path file, std::uint64_t offset, const std::string& what)
    : std::runtime_error(file.string() + " at byte " + std::to_string(offset) + ": " + what),
      file_(std::move(file)),
      offset_(offset) {}

LinkLogWriter::LinkLogWriter(std::filesystem::path file, std::string device, RecordClock clock)
    : file_(std::move(file)), clock_(std::move(clock)), out_(file_, std::ios::binary | std::ios::trunc) {
  if (!out_) throw std::runtime_error("cannot create " + file_.string());
  std::string header(kMagic.begin(), kMagic.end());
  put<std::uint16_t>(header, kLinkLogVersion);
  put<std::uint16_t>(header, static_cast<std::uint16_t>(device.size()));
  header += device;
  out_.write(header.data(), static_cast<std::streamsize>(header.size()));
  out_.flush();
}

void LinkLogWriter::append(Direction direction, const void* data, std::size_t size) {
  // A driver's read_some never exceeds its buffer, far below kMaxChunk; split anyway so the
  // reader's bound holds for any port.
  const auto* p = static_cast<const std::uint8_t*>(data);
  std::lock_guard lock(mu_);
  const std::int64_t t = clock_();
  while (size > 0) {
    const std::size_t n = std::min<std::size_t>(size, kMaxChunk);
    std::string rec;
    put<std::uint8_t>(rec, static_cast<std::uint8_t>(direction));
    put<std::uint64_t>(rec, static_cast<std::uint64_t>(t));
    put<std::uint32_t>(rec, static_cast<std::uint32_t>(n));
    rec.append(reinterpret_cast<const char*>(p), n);
    out_.write(rec.data(), static_cast<std::streamsize>(rec.size()));
    (direction == Direction::to_device ? to_device_ : from_device_) += n;
    p += n;
    size -= n;
  }
  out_.flush();
}

std::uint64_t LinkLogWriter::bytes(Direction direction) const {
  std::lock_guard lock(mu_);
  return direction == Direction::to_device ? to_device_ : from_device_;
}

LinkLog read_link_log(const std::filesystem::path& file, TornTail torn_tail) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw RecordingError(file, 0, "cannot open");
  const std::vector<std::uint8_t> data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  Cursor c(file, data);
  const auto magic = c.bytes(kMagic.size(), 0, "header");
  if (!std::equal(magic.begin(), magic.end(), kMagic.begin())) throw RecordingError(file, 0, "not a minder link log (bad magic)");
  const auto version = c.get<std::uint16_t>(8, "header");
  if (version != kLinkLogVersion)
    throw RecordingError(file, 8, "link log version " + std::to_string(version) + ", this build reads " +
                                      std::to_string(kLinkLogVersion));
  const auto name_len = c.get<std::uint16_t>(10, "header");
  const auto name = c.bytes(name_len, 12, "device name");
  LinkLog log{std::string(name.begin(), name.end()), {}};
  std::int64_t last_t = 0;
  constexpr std::size_t kRecordHeader = 1 + 8 + 4;
  while (!c.done()) {
    const std::uint64_t record = c.at();
    if (torn_tail == TornTail::drop) {
      const auto n = c.peek_u32(1 + 8);
      // A prefix of a valid record: the last write, cut by the crash. A bad length is no prefix.
      if (!n || (*n >= 1 && *n <= kMaxChunk && c.left() < kRecordHeader + *n)) break;
    }
    LinkChunk chunk;
    const auto dir = c.get<std::uint8_t>(record, "record");
    if (dir > 1) throw RecordingError(file, record, "bad direction " + std::to_string(dir));
    chunk.direction = static_cast<Direction>(dir);
    chunk.t_ns = static_cast<std::int64_t>(c.get<std::uint64_t>(record, "record"));
    if (chunk.t_ns < last_t || chunk.t_ns < 0) throw RecordingError(file, record, "time goes backwards");
    last_t = chunk.t_ns;
    const auto n = c.get<std::uint32_t>(record, "record");
    if (n == 0 || n > kMaxChunk) throw RecordingError(file, record, "bad chunk length " + std::to_string(n));
    chunk.bytes = c.bytes(n, record, "record");
    log.chunks.push_back(std::move(chunk));
  }
  return log;
}

}  // namespace minder::hw
