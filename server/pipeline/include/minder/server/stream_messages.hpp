// The JSON messages of the WebSocket stream and their REST snapshots. Every message carries
// "type", "seq" (the frame's sequence number) and "t" (the frame's time in seconds) so clients
// can join topics. Pure functions; thread-safe.
#pragma once

#include <minder/core/types.hpp>

#include <nlohmann/json.hpp>

namespace minder::server {

[[nodiscard]] const char* to_string(core::TrackState s);
[[nodiscard]] const char* to_string(core::Role r);
[[nodiscard]] nlohmann::json to_json(const core::Identity& id);
[[nodiscard]] nlohmann::json to_json(const core::Track& t);
[[nodiscard]] nlohmann::json box_json(const cv::Rect2f& r);

// {"type":"tracks","seq","t","width","height","tracks":[…],"detections":[…]}
[[nodiscard]] nlohmann::json tracks_message(const core::FrameResult& r);
// {"type":"identity","seq","t","track_id","person_id","name","role","votes","share","distance"}
[[nodiscard]] nlohmann::json identity_message(const core::FrameResult& r, const core::Track& t);
// {"type":"attention","seq","t","track_id","person_id","yaw","pitch","roll","pose_class","confidence",
//  "target":{"object_id","name","angle_deg"}|null,"dwell_ms"}; `person_id` from the track's identity.
[[nodiscard]] nlohmann::json attention_message(const core::FrameResult& r, const core::TrackAttention& a);
// {"type":"event","seq","t","kind":"attention_start"|"attention_end","track_id","target":{…},"dwell_ms"}
[[nodiscard]] nlohmann::json attention_event_message(const core::FrameResult& r, const core::AttentionEvent& e);
// {"type":"frame","seq","t","width","height","overlay":false} — the header before each JPEG
[[nodiscard]] nlohmann::json frame_header(const core::FrameResult& r, int jpeg_width, int jpeg_height);

}  // namespace minder::server
