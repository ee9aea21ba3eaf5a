#include <minder/server/frame_messages.hpp>

#include <minder/server/stream_messages.hpp>

namespace minder::server {
using nlohmann::json;

std::vector<StreamMessage> FrameMessages::of(const FrameOutcome& o, const json& control) {
  const core::FrameResult& r = o.result;
  std::vector<StreamMessage> out;
  std::vector<json> events;
  out.push_back({"tracks", tracks_message(r)});
  for (const std::size_t i : o.identity_changed) {
    json m = identity_message(r, r.tracks[i]);
    json e = m;
    e["type"] = "event";
    e["kind"] = "identity";
    out.push_back({"identities", std::move(m)});
    events.push_back(std::move(e));
  }
  for (const auto& a : r.attention) out.push_back({"attention", attention_message(r, a)});
  if (!control.is_null()) {
    json c = control;
    c["seq"] = r.seq;
    c["t"] = r.t;
    out.push_back({"control", std::move(c)});
  }
  for (const auto& e : r.attention_events) out.push_back({"events", attention_event_message(r, e)});
  for (auto& e : events) out.push_back({"events", std::move(e)});
  for (auto& e : scene_.on_frame(r, control)) out.push_back({"events", std::move(e)});
  return out;
}

bool recorded_topic(std::string_view topic) {
  return topic == "tracks" || topic == "identities" || topic == "attention" || topic == "control";
}

const json& control_message(const std::vector<StreamMessage>& messages) {
  static const json none = nullptr;
  for (const auto& m : messages)
    if (m.topic == "control") return m.body;
  return none;
}

}  // namespace minder::server
