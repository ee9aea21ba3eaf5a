#include <minder/server/identity_changes.hpp>

namespace minder::server {

std::vector<const core::Track*> IdentityChanges::update(const core::FrameResult& r) {
  std::vector<const core::Track*> changed;
  std::map<int, std::pair<std::optional<std::int64_t>, core::Role>> now;
  for (const auto& t : r.tracks) {
    const auto key = std::make_pair(t.identity.person_id, t.identity.role);
    now[t.id] = key;
    auto it = last_.find(t.id);
    if (it != last_.end() && it->second == key) continue;
    if (it == last_.end() && !t.identity.person_id && t.identity.window == 0) continue;  // no vote yet
    changed.push_back(&t);
  }
  last_ = std::move(now);
  return changed;
}

}  // namespace minder::server
