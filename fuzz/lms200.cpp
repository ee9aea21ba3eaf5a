// SICK LMS200: the telegram framer (with ACK/NAK) and the measured-values decoder over arbitrary
// scanner bytes; every telegram found re-encodes to a telegram the framer reads back.
#include "fuzz_support.hpp"

#include <minder/hardware/codec/lms200.hpp>

#include <algorithm>
#include <vector>

using namespace minder::hw;
using minder::fuzz::require;

namespace {

bool same(const lms200::Event& a, const lms200::Event& b) {
  if (a.index() != b.index()) return false;
  const auto* ta = std::get_if<lms200::Telegram>(&a);
  const auto* tb = std::get_if<lms200::Telegram>(&b);
  return !ta || (ta->address == tb->address && ta->payload == tb->payload);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const minder::fuzz::Input in(data, size);
  lms200::Framer whole;
  const auto events = whole.feed(in);

  lms200::Framer pieces;
  const auto chunked = minder::fuzz::collect_in_chunks(in, [&](ByteView piece) { return pieces.feed(piece); });
  require(std::ranges::equal(chunked, events, [](const auto& a, const auto& b) { return same(a, b); }), "framing does not depend on how the bytes arrive");

  for (const auto& e : events) {
    const auto* t = std::get_if<lms200::Telegram>(&e);
    if (!t) continue;
    require(!t->payload.empty() && t->payload.size() <= lms200::kMaxPayload, "payload within 1..kMaxPayload");
    lms200::Framer again;
    const auto back = again.feed(lms200::telegram(t->address, t->payload));
    require(back.size() == 1 && same(back[0], e), "a telegram re-encodes to itself");
    if (const auto scan = lms200::decode_measurement(t->payload))
      for (const auto& r : scan->ranges_m) require(!r || (*r > 0.0F && *r < 82.0F), "a range is positive and below 8191 cm");
  }
  (void)lms200::decode_measurement(in);
  return 0;
}
