// The `events` stream messages derived frame by frame besides the identity and attention ones:
// each {"type":"event","seq","t","kind",…} (OpenAPI EventMessage), kind
//   identity_left   a live track that had an answer (a person, or a voted role) was lost or is
//                   gone: "track_id","person_id","name","role" of its last answer
//   master_present  a live track's identity is the master, none was: "track_id","person_id","name"
//   master_gone     no live master track for `master_gone_after_s` of frame time: "person_id","name"
//   control         the control state or mode changed: "state","mode","reason"
// A track is live while confirmed or occluded. The grace before master_gone keeps a master who
// is briefly lost and re-acquired (a new track) from reading as leaving and coming back.
// Not thread-safe: one frame at a time (the perception strand).
#pragma once

#include <minder/core/types.hpp>

#include <nlohmann/json.hpp>

#include <map>
#include <optional>
#include <vector>

namespace minder::server {

class SceneEvents {
 public:
  explicit SceneEvents(double master_gone_after_s = 2.0) : gone_after_s_(master_gone_after_s) {}

  // `control`: the frame's `control` message, or null without robot control.
  [[nodiscard]] std::vector<nlohmann::json> on_frame(const core::FrameResult& r, const nlohmann::json& control);

 private:
  double gone_after_s_;
  std::map<int, core::Identity> answered_;   // live tracks with an answer, by id
  std::optional<core::Identity> master_;     // the master while present
  std::optional<double> master_last_seen_t_;
  nlohmann::json control_key_;               // [state, mode] of the last control message
};

}  // namespace minder::server
