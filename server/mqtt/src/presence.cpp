#include <minder/mqtt/presence.hpp>

#include <ctime>

namespace minder::mqtt {

using nlohmann::json;

bool Presence::on_tracks(const json& m, Clock::time_point now) {
  json in_view = json::array();
  int strangers = 0;
  bool master = false;
  for (const auto& t : m.value("tracks", json::array())) {
    const auto st = t.value("state", "");
    if (st != "confirmed" && st != "occluded") continue;
    const auto& id = t.contains("identity") ? t["identity"] : json::object();
    const json person = id.value("person_id", json());
    const auto role = id.value("role", "stranger");
    if (person.is_number_integer()) {
      last_seen_[person.get<std::int64_t>()] = now;
      in_view.push_back({{"track_id", t.value("id", 0)}, {"person_id", person}, {"name", id.value("name", json())}, {"role", role}});
    } else {
      ++strangers;
    }
    master = master || role == "master";
  }
  const bool changed = state_["in_view"] != in_view || state_["strangers"] != strangers || state_["master_present"] != master;
  state_["in_view"] = std::move(in_view);
  state_["strangers"] = strangers;
  state_["master_present"] = master;
  return changed;
}

bool Presence::on_control(const json& m) {
  const json mode = m.value("mode", json()), state = m.value("state", json());
  const bool changed = state_["mode"] != mode || state_["control_state"] != state;
  state_["mode"] = mode;
  state_["control_state"] = state;
  return changed;
}

json Presence::person_state(const Person& p, Clock::time_point now) const {
  bool in_view = false;
  for (const auto& v : state_["in_view"]) in_view = in_view || v["person_id"] == p.id;
  const auto it = last_seen_.find(p.id);
  const bool home = in_view || (it != last_seen_.end() && std::chrono::duration<double>(now - it->second).count() < away_after_);
  return {{"person_id", p.id},
          {"name", p.name},
          {"state", home ? "home" : "away"},
          {"in_view", in_view},
          {"last_seen", it == last_seen_.end() ? json(nullptr) : json(iso8601(it->second))}};
}

std::string iso8601(Presence::Clock::time_point t) {
  const std::time_t s = Presence::Clock::to_time_t(t);
  std::tm tm{};
  ::gmtime_r(&s, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

}  // namespace minder::mqtt
