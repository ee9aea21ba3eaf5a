// VISCA: the stream framer and the reply classifier over arbitrary camera bytes.
#include "fuzz_support.hpp"

#include <minder/hardware/codec/visca.hpp>

using namespace minder::hw;
using minder::fuzz::require;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const minder::fuzz::Input in(data, size);
  visca::Framer whole;
  const auto packets = whole.feed(in);

  visca::Framer pieces;
  const auto chunked = minder::fuzz::collect_in_chunks(in, [&](ByteView piece) { return pieces.feed(piece); });
  require(chunked == packets, "framing does not depend on how the bytes arrive");
  require(pieces.discarded() == whole.discarded(), "the discarded count does not depend on the reads");

  std::size_t framed = 0;
  for (const auto& p : packets) {
    framed += p.size();
    require(p.size() >= visca::kMinPacket && p.size() <= visca::kMaxPacket, "packet size within 3..16");
    require((p.front() & 0x80) != 0 && p.back() == visca::kTerminator, "packet starts at a header, ends at FF");
    if (const auto r = visca::parse_reply(p)) {
      require(r->data.size() + 3 <= p.size(), "reply data inside the packet");
      (void)visca::error_name(r->error);
      (void)visca::get_nibbles(r->data, static_cast<int>(std::min<std::size_t>(r->data.size(), 4)));
    }
  }
  require(framed + whole.discarded() <= size, "no byte framed twice");
  (void)visca::parse_reply(in);
  return 0;
}
