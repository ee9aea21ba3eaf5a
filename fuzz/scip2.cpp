// Hokuyo SCIP 2.0: the block framer, response parsing, parameter fields and scan decoding over
// arbitrary sensor text.
#include "fuzz_support.hpp"

#include <minder/hardware/codec/scip2.hpp>

#include <string>
#include <vector>

using namespace minder::hw;
using minder::fuzz::require;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const minder::fuzz::Input in(data, size);
  const std::string_view text = minder::fuzz::as_text(in);
  scip2::Framer whole;
  const auto blocks = whole.feed(text);

  scip2::Framer pieces;
  const auto chunked =
      minder::fuzz::collect_in_chunks(in, [&](minder::fuzz::Input piece) { return pieces.feed(minder::fuzz::as_text(piece)); });
  require(chunked == blocks, "framing does not depend on how the text arrives");
  require(pieces.discarded() == whole.discarded(), "the discarded count does not depend on the reads");

  for (const auto& block : blocks) {
    require(!block.empty() && block.size() <= scip2::kMaxResponse, "block size within 1..kMaxResponse");
    const auto r = scip2::parse_response(block);
    if (!r) continue;
    require(r->status.size() == 2, "status is two characters");
    (void)scip2::parse_fields(*r);
    for (const int chars : {2, 3})
      if (const auto scan = scip2::decode_scan(*r, chars))
        for (const auto v : scan->values) require(v < (1u << (6 * chars)), "a value fits its characters");
  }

  if (const auto line = scip2::checked_payload(text)) require(line->size() < size, "the sum is removed");
  if (!text.empty()) {
    const std::string summed = scip2::with_sum(text);
    const auto again = scip2::checked_payload(summed);
    require(again && *again == text, "with_sum is undone by checked_payload");
  }
  if (size <= 4) {
    if (const auto v = scip2::decode(text)) {
      const auto chars = static_cast<int>(size);
      require(scip2::encode(*v, chars) == text, "decode and encode are inverse");
    }
  }
  return 0;
}
