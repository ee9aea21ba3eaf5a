#pragma once
// The newest frame's REST snapshots (GET /api/v1/tracks, GET /api/v1/attention) and the ids of
// its live tracks, kept from the frame's stream messages: a FrameSink. Thread-safe: the
// perception strand remembers, any thread reads.
#include <minder/server/frame_sink.hpp>

#include <minder/core/types.hpp>

#include <nlohmann/json.hpp>

#include <mutex>
#include <set>
#include <vector>

namespace minder::server {

class LatestFrame final : public FrameSink {
 public:
  // `messages` are FrameMessages::of's for `r`: `tracks` first, then the rest.
  void remember(const core::FrameResult& r, const std::vector<StreamMessage>& messages);
  void on_frame(const ProcessedFrame& f) override { remember(f.outcome.result, f.messages); }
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
