// VISCA over IP: datagram decoding, and encoding back to the same bytes.
#include "fuzz_support.hpp"

#include <minder/hardware/codec/visca_ip.hpp>

using namespace minder::hw;
using minder::fuzz::require;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const ByteView in(data, size);
  const auto m = visca_ip::decode(in);
  if (!m) return 0;
  require(!m->payload.empty() && m->payload.size() <= visca_ip::kMaxPayload, "payload within 1..16 bytes");
  const Bytes again = visca_ip::encode(*m);
  require(again == Bytes(in.begin(), in.end()), "a decoded datagram encodes to the same bytes");
  (void)visca_ip::to_string(m->type);
  (void)visca_ip::control_error_of(*m);
  (void)visca_ip::request_type(m->payload);
  return 0;
}
