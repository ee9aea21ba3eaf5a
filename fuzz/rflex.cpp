// RWI rFLEX: the unstuffing framer and the sonar report over arbitrary base bytes; every packet
// found re-encodes to one the framer reads back.
#include "fuzz_support.hpp"

#include <minder/hardware/codec/rflex.hpp>

#include <algorithm>
#include <vector>

using namespace minder::hw;
using minder::fuzz::require;

namespace {

bool same(const rflex::Packet& a, const rflex::Packet& b) {
  return a.port == b.port && a.id == b.id && a.opcode == b.opcode && a.data == b.data;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const minder::fuzz::Input in(data, size);
  rflex::Framer whole;
  const auto packets = whole.feed(in);

  rflex::Framer pieces;
  const auto chunked = minder::fuzz::collect_in_chunks(in, [&](ByteView piece) { return pieces.feed(piece); });
  require(std::ranges::equal(chunked, packets, [](const auto& a, const auto& b) { return same(a, b); }), "framing does not depend on how the bytes arrive");
  require(pieces.discarded() == whole.discarded(), "the discarded count does not depend on the reads");

  for (const auto& p : packets) {
    require(p.data.size() <= 255, "LEN is one byte");
    rflex::Framer again;
    const auto back = again.feed(rflex::encode(p));
    require(back.size() == 1 && same(back[0], p), "a packet re-encodes to itself");
    if (const auto report = rflex::parse_sonar_report(p)) {
      const auto rebuilt = rflex::parse_sonar_report(rflex::sonar_report(*report));
      require(rebuilt && rebuilt->readings.size() == report->readings.size() && rebuilt->retval == report->retval &&
                  rebuilt->timestamp == report->timestamp,
              "a sonar report re-encodes to itself");
    }
  }
  return 0;
}
