#include <minder/server/scene_events.hpp>

#include <minder/server/stream_messages.hpp>

namespace minder::server {
namespace {

using nlohmann::json;

bool live(const core::Track& t) { return t.state == core::TrackState::confirmed || t.state == core::TrackState::occluded; }

json event(const core::FrameResult& r, const char* kind) {
  return {{"type", "event"}, {"seq", r.seq}, {"t", r.t}, {"kind", kind}};
}

json person_fields(const core::Identity& id) {
  return {{"person_id", id.person_id ? json(*id.person_id) : json(nullptr)}, {"name", id.name ? json(*id.name) : json(nullptr)}};
}

}  // namespace

std::vector<json> SceneEvents::on_frame(const core::FrameResult& r, const json& control) {
  std::vector<json> out;
  std::map<int, core::Identity> answered;
  const core::Track* master = nullptr;
  for (const auto& t : r.tracks) {
    if (!live(t)) continue;
    if (t.identity.person_id || t.identity.window > 0) answered[t.id] = t.identity;
    if (t.identity.role == core::Role::master && !master) master = &t;
  }
  for (const auto& [id, who] : answered_)
    if (!answered.count(id)) {
      json e = event(r, "identity_left");
      e["track_id"] = id;
      e.update(person_fields(who));
      e["role"] = to_string(who.role);
      out.push_back(std::move(e));
    }
  answered_ = std::move(answered);

  if (master) {
    if (!master_) {
      json e = event(r, "master_present");
      e["track_id"] = master->id;
      e.update(person_fields(master->identity));
      out.push_back(std::move(e));
    }
    master_ = master->identity;
    master_last_seen_t_ = r.t;
  } else if (master_ && master_last_seen_t_ && r.t - *master_last_seen_t_ >= gone_after_s_) {
    json e = event(r, "master_gone");
    e.update(person_fields(*master_));
    out.push_back(std::move(e));
    master_.reset();
  }

  if (control.is_object()) {
    const json key = {control.value("state", json()), control.value("mode", json())};
    if (!control_key_.is_null() && key != control_key_) {
      json e = event(r, "control");
      e["state"] = key[0];
      e["mode"] = key[1];
      e["reason"] = control.value("reason", "");
      out.push_back(std::move(e));
    }
    control_key_ = key;
  }
  return out;
}

}  // namespace minder::server
