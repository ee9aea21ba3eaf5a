#include <minder/server/stream_messages.hpp>

#include <cmath>

namespace minder::server {
namespace {

// Pixel values are sent with 0.1 px resolution: enough for overlays, and stable text for diffs.
double round1(double v) { return std::round(v * 10.0) / 10.0; }

}  // namespace

const char* to_string(core::TrackState s) {
  switch (s) {
    case core::TrackState::tentative: return "tentative";
    case core::TrackState::confirmed: return "confirmed";
    case core::TrackState::occluded: return "occluded";
    case core::TrackState::lost: return "lost";
  }
  return "unknown";
}

const char* to_string(core::Role r) {
  switch (r) {
    case core::Role::master: return "master";
    case core::Role::known: return "known";
    case core::Role::stranger: return "stranger";
  }
  return "unknown";
}

nlohmann::json box_json(const cv::Rect2f& r) {
  return {round1(r.x), round1(r.y), round1(r.width), round1(r.height)};
}

const char* to_string(core::MatchVerdict v) {
  switch (v) {
    case core::MatchVerdict::named: return "named";
    case core::MatchVerdict::beyond_threshold: return "beyond_threshold";
    case core::MatchVerdict::nearer_stranger: return "nearer_stranger";
  }
  return "named";
}

nlohmann::json or_null(const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); }

nlohmann::json to_json(const core::Identity& id) {
  nlohmann::json j{{"person_id", id.person_id ? nlohmann::json(*id.person_id) : nlohmann::json(nullptr)},
          {"name", id.name ? nlohmann::json(*id.name) : nlohmann::json(nullptr)},
          {"role", to_string(id.role)},
          {"votes", id.votes},
          {"window", id.window},
          {"share", std::round(id.share * 1000.0) / 1000.0},
          {"distance", or_null(id.distance)}};
  // Why the face was named or refused: only with a match, so identities without one read as
  // they always have.
  if (id.distance) {
    j["threshold"] = or_null(id.threshold);
    j["margin"] = or_null(id.margin);
    j["verdict"] = id.verdict ? nlohmann::json(to_string(*id.verdict)) : nlohmann::json(nullptr);
  }
  return j;
}

nlohmann::json to_json(const core::Track& t) {
  return {{"id", t.id},
          {"box", box_json(t.box)},
          {"ellipse",
           {{"center", {round1(t.ellipse.center.x), round1(t.ellipse.center.y)}},
            {"axes", {round1(t.ellipse.axes.width), round1(t.ellipse.axes.height)}},
            {"angle_deg", round1(t.ellipse.angle_deg)}}},
          {"score", std::round(t.score * 1000.0) / 1000.0},
          {"state", to_string(t.state)},
          {"velocity", {round1(t.velocity.x), round1(t.velocity.y)}},
          {"identity", to_json(t.identity)},
          {"age_frames", t.age_frames}};
}

nlohmann::json tracks_message(const core::FrameResult& r) {
  nlohmann::json tracks = nlohmann::json::array();
  for (const auto& t : r.tracks) tracks.push_back(to_json(t));
  nlohmann::json detections = nlohmann::json::array();
  for (const auto& d : r.detections)
    detections.push_back({{"box", box_json(d.box)}, {"score", std::round(d.score * 1000.0) / 1000.0}});
  return {{"type", "tracks"}, {"seq", r.seq},          {"t", r.t},           {"width", r.width},
          {"height", r.height}, {"tracks", tracks}, {"detections", detections}};
}

nlohmann::json identity_message(const core::FrameResult& r, const core::Track& t) {
  nlohmann::json m = to_json(t.identity);
  m.erase("window");
  m["type"] = "identity";
  m["seq"] = r.seq;
  m["t"] = r.t;
  m["track_id"] = t.id;
  return m;
}

namespace {

const char* to_string(core::PoseClass p) {
  switch (p) {
    case core::PoseClass::left: return "left";
    case core::PoseClass::front: return "front";
    case core::PoseClass::right: return "right";
  }
  return "front";
}

nlohmann::json target_json(const core::AttentionTarget& t) {
  return {{"object_id", t.object_id}, {"name", t.name}, {"angle_deg", round1(t.angle_deg)}};
}

}  // namespace

nlohmann::json attention_message(const core::FrameResult& r, const core::TrackAttention& a) {
  nlohmann::json person = nullptr;
  for (const auto& t : r.tracks)
    if (t.id == a.track_id && t.identity.person_id) person = *t.identity.person_id;
  return {{"type", "attention"},
          {"seq", r.seq},
          {"t", r.t},
          {"track_id", a.track_id},
          {"person_id", person},
          {"yaw", round1(a.yaw_deg)},
          {"pitch", round1(a.pitch_deg)},
          {"roll", round1(a.roll_deg)},
          {"pose_class", to_string(a.pose_class)},
          {"confidence", std::round(a.confidence * 1000.0) / 1000.0},
          {"target", a.target ? target_json(*a.target) : nlohmann::json(nullptr)},
          {"dwell_ms", std::round(a.dwell_ms)}};
}

nlohmann::json attention_event_message(const core::FrameResult& r, const core::AttentionEvent& e) {
  return {{"type", "event"},
          {"seq", r.seq},
          {"t", r.t},
          {"kind", e.kind == core::AttentionEventKind::start ? "attention_start" : "attention_end"},
          {"track_id", e.track_id},
          {"target", target_json(e.target)},
          {"dwell_ms", std::round(e.dwell_ms)}};
}

nlohmann::json frame_header(const core::FrameResult& r, int jpeg_width, int jpeg_height) {
  return {{"type", "frame"},       {"seq", r.seq},           {"t", r.t},        {"width", jpeg_width},
          {"height", jpeg_height}, {"frame_width", r.width}, {"frame_height", r.height}, {"overlay", false}};
}

}  // namespace minder::server
