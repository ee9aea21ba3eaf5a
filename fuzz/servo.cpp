// Pololu / Mini SSC II servo controller: the controller never replies, so the bytes a
// controller parses are the only servo input there is; the controller-side decoder (the
// simulator's) over arbitrary bytes, in both protocols.
#include "fuzz_support.hpp"

#include <minder/hardware/codec/servo.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

using namespace minder::hw;
using minder::fuzz::require;

namespace {

bool same(const servo::ServoEvent& a, const servo::ServoEvent& b) {
  return a.channel == b.channel && a.pulse_us == b.pulse_us && a.speed == b.speed;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const minder::fuzz::Input in(data, size);
  for (const auto protocol : {servo::Protocol::pololu, servo::Protocol::minissc}) {
    servo::Decoder whole(protocol);
    const auto events = whole.feed(in);
    servo::Decoder pieces(protocol);
    const auto chunked = minder::fuzz::collect_in_chunks(in, [&](ByteView piece) { return pieces.feed(piece); });
    require(std::ranges::equal(chunked, events, [](const auto& a, const auto& b) { return same(a, b); }), "decoding does not depend on how the bytes arrive");
    require(pieces.discarded() == whole.discarded(), "the discarded count does not depend on the reads");
    for (const auto& e : events) {
      require(e.channel < 128, "a channel is a 7-bit number");
      if (e.pulse_us) require(std::isfinite(*e.pulse_us) && *e.pulse_us >= 0.0 && *e.pulse_us < 8192.0, "a pulse is finite and in range");
    }
  }
  return 0;
}
