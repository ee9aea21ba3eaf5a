#include <minder/server/track_corrections.hpp>

#include <algorithm>
#include <set>

namespace minder::server {

void TrackCorrections::correct(int track_id, std::optional<core::recognize::Person> who) {
  std::lock_guard lock(mutex_);
  corrections_[track_id] = std::move(who);
}

void TrackCorrections::follow(std::optional<int> track_id) {
  std::lock_guard lock(mutex_);
  follow_ = track_id;
}

std::optional<int> TrackCorrections::followed() const {
  std::lock_guard lock(mutex_);
  return follow_;
}

void TrackCorrections::apply(core::FrameResult& r) {
  std::set<int> ids;
  for (const auto& t : r.tracks) ids.insert(t.id);
  std::lock_guard lock(mutex_);
  std::erase_if(corrections_, [&](const auto& kv) { return !ids.count(kv.first); });
  if (follow_ && !ids.count(*follow_)) follow_.reset();
  for (auto& t : r.tracks) {
    auto it = corrections_.find(t.id);
    if (it == corrections_.end()) continue;
    core::Identity id;
    if (it->second) {
      id.person_id = it->second->id;
      id.name = it->second->name;
      id.role = it->second->role;
    }
    id.votes = id.window = std::max(1, t.identity.window);
    id.share = 1.0;
    t.identity = id;
  }
}

}  // namespace minder::server
