// Which tracks' answers (person or role) changed since the previous frame: the tracks an
// `identity` message is sent for. A new track counts once it has a vote or a person.
// Not thread-safe: one frame at a time (the perception strand, or a replay).
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <utility>
#include <vector>

#include <minder/core/types.hpp>

namespace minder::server {

class IdentityChanges {
 public:
  [[nodiscard]] std::vector<const core::Track*> update(const core::FrameResult& r);

 private:
  std::map<int, std::pair<std::optional<std::int64_t>, core::Role>> last_;
};

}  // namespace minder::server
