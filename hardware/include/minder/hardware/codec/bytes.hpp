// The byte vocabulary shared by every protocol codec: an owned frame and a read-only view.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace minder::hw {

using Bytes = std::vector<std::uint8_t>;
using ByteView = std::span<const std::uint8_t>;

}  // namespace minder::hw
