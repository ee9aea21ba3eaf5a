// The stream messages of one processed frame — the one place they are made. minderd broadcasts
// them, the recorder stores those of the recorded topics, a replay prints those, so what is
// recorded, replayed and evaluated is what is broadcast.
//
// Order: `tracks`; an `identities` message per track whose answer changed; an `attention` message
// per tracked face; `control` when a control loop decided on the frame (its message stamped with
// the frame's seq and t); then `events`: attention starts and ends, identity changes, scene events
// (SceneEvents). The same frames and control messages give the same messages.
//
// Not thread-safe: one frame at a time, in frame order (the scene events remember the last frame).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include <minder/server/frame_processor.hpp>
#include <minder/server/scene_events.hpp>

namespace minder::server {

struct StreamMessage {
  std::string topic;  // the stream topic: tracks, identities, attention, control, events
  nlohmann::json body;
};

class FrameMessages {
 public:
  // `control`: the control loop's message for this frame, or null when no control loop runs.
  [[nodiscard]] std::vector<StreamMessage> of(const FrameOutcome& outcome, const nlohmann::json& control);

 private:
  SceneEvents scene_;
};

// The topics a recording stores (messages.jsonl) and a replay reproduces: tracks, identities,
// attention and control. Events are left out: they follow from those.
[[nodiscard]] bool recorded_topic(std::string_view topic);

// The body of the frame's `control` message, or null JSON when no control loop decided on it.
[[nodiscard]] const nlohmann::json& control_message(const std::vector<StreamMessage>& messages);

}  // namespace minder::server
