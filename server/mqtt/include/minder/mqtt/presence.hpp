// Who is in view, whether the master is present and what the robot does, derived from the
// WebSocket stream's `tracks` and `control` messages: the retained <base>/state document and the
// per-person home / away states of Home Assistant's sensors.
//
// A track is in view while it is confirmed or occluded (tentative tracks are not yet a person,
// lost ones are gone). A person is "home" while in view and for `away_after_s` after they were
// last seen, then "away"; never seen since start = "away" with last_seen null.
// Not thread-safe: one thread (the bridge's worker).
#pragma once

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdint>
#include <map>
#include <optional>
#include <string>

namespace minder::mqtt {

struct Person {
  std::int64_t id = 0;
  std::string name;
  std::string role;  // "master" | "known"
  bool operator==(const Person&) const = default;
};

class Presence {
 public:
  using Clock = std::chrono::system_clock;
  explicit Presence(double away_after_s) : away_after_(away_after_s) {}

  // Each returns whether state() changed.
  bool on_tracks(const nlohmann::json& tracks_message, Clock::time_point now);
  bool on_control(const nlohmann::json& control_message);

  // {"in_view":[{"track_id","person_id","name","role"}…],"strangers":N,"master_present":bool,
  //  "mode":"auto"|"manual"|"stopped"|null,"control_state":"idle"|…|null}
  [[nodiscard]] const nlohmann::json& state() const { return state_; }
  // {"person_id","name","state":"home"|"away","in_view":bool,"last_seen":"2026-01-01T12:00:00Z"|null}
  [[nodiscard]] nlohmann::json person_state(const Person& p, Clock::time_point now) const;

 private:
  double away_after_;
  nlohmann::json state_ = {{"in_view", nlohmann::json::array()}, {"strangers", 0}, {"master_present", false},
                           {"mode", nullptr}, {"control_state", nullptr}};
  std::map<std::int64_t, Clock::time_point> last_seen_;
};

// UTC, seconds resolution: "2026-01-01T12:00:00Z".
[[nodiscard]] std::string iso8601(Presence::Clock::time_point t);

}  // namespace minder::mqtt
