// Helpers shared by the libFuzzer targets in fuzz/.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <span>
#include <string_view>
#include <utility>

namespace minder::fuzz {

using Input = std::span<const std::uint8_t>;

// Aborts when an invariant of the code under test does not hold, so libFuzzer keeps the input
// as a crash (exceptions and sanitizer reports are caught by libFuzzer itself).
inline void require(bool ok, const char* invariant) {
  if (ok) return;
  std::fprintf(stderr, "fuzz invariant broken: %s\n", invariant);
  std::abort();
}

// Calls `feed` with consecutive pieces of `data` of 1..16 bytes, sizes drawn from the input's
// first byte, so a framer sees frames split across reads at every position.
template <class Feed>
void feed_in_chunks(Input data, Feed&& feed) {
  std::uint32_t state = data.empty() ? 1u : data[0] * 2654435761u + 1u;
  std::size_t at = 0;
  while (at < data.size()) {
    state = state * 1103515245u + 12345u;
    const std::size_t n = std::min<std::size_t>(data.size() - at, 1 + (state >> 16) % 16);
    feed(data.subspan(at, n));
    at += n;
  }
}

// Everything `feed` returns for `data` given in pieces (feed_in_chunks), in order.
template <class Feed>
auto collect_in_chunks(Input data, Feed&& feed) {
  decltype(feed(data)) all;
  feed_in_chunks(data, [&](Input piece) {
    for (auto& x : feed(piece)) all.push_back(std::move(x));
  });
  return all;
}

inline std::string_view as_text(Input data) {
  return {reinterpret_cast<const char*>(data.data()), data.size()};
}

// The text before the first NUL byte and the text after it (empty when there is none): targets
// that take two documents read them from one input this way.
inline std::pair<std::string_view, std::string_view> split_at_nul(std::string_view text) {
  const auto nul = text.find('\0');
  if (nul == std::string_view::npos) return {text, {}};
  return {text.substr(0, nul), text.substr(nul + 1)};
}

}  // namespace minder::fuzz
