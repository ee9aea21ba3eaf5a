#pragma once
// The newest frame's REST snapshots (GET /api/v1/tracks, GET /api/v1/attention) and the ids of
// its live tracks, kept from the frame's stream messages. Thread-safe: the perception strand
// remembers, any thread reads.
#include <minder/server/frame_messages.hpp>

#include <minder/core/types.hpp>

#include <nlohmann/json.hpp>

#include <mutex>
#include <set>
#include <vector>

namespace minder::server {

class LatestFrame {
 public:
  // `messages` are FrameMessages::of's for `r`: `tracks` first, then the rest.
  void remember(const core::FrameResult& r, const std::vector<StreamMessage>& messages);
  [[nodiscard]] nlohmann::json tracks() const;     // an empty `tracks` message before the first frame
  [[nodiscard]] nlohmann::json attention() const;  // an `attention_state` message
  [[nodiscard]] bool track_alive(int id) const;

 private:
  mutable std::mutex mutex_;
  nlohmann::json tracks_;
  nlohmann::json attention_;
  std::set<int> live_tracks_;
};

}  // namespace minder::server
