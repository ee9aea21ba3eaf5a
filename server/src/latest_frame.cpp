#include "latest_frame.hpp"

namespace minder::server {

using nlohmann::json;

void LatestFrame::remember(const core::FrameResult& r, const std::vector<StreamMessage>& messages) {
  json attention = json::array();
  for (const auto& m : messages)
    if (m.topic == "attention") attention.push_back(m.body);
  std::lock_guard lock(mutex_);
  tracks_ = messages.front().body;  // `tracks` comes first
  live_tracks_.clear();
  for (const auto& t : r.tracks)
    if (t.state != core::TrackState::lost) live_tracks_.insert(t.id);
  attention_ = {{"type", "attention_state"}, {"seq", r.seq}, {"t", r.t}, {"attention", attention}};
}

json LatestFrame::tracks() const {
  std::lock_guard lock(mutex_);
  return tracks_.is_null() ? json{{"type", "tracks"}, {"seq", 0}, {"t", 0.0}, {"tracks", json::array()}, {"detections", json::array()}}
                           : tracks_;
}

json LatestFrame::attention() const {
  std::lock_guard lock(mutex_);
  return attention_.is_null() ? json{{"type", "attention_state"}, {"seq", 0}, {"t", 0.0}, {"attention", json::array()}}
                              : attention_;
}

bool LatestFrame::track_alive(int id) const {
  std::lock_guard lock(mutex_);
  return live_tracks_.count(id) != 0;
}

}  // namespace minder::server
