// The messages one processed frame produces, as minder-eval replay prints them and a recording
// stores them (messages.jsonl): `tracks`, then an `identity` per track whose answer changed, then
// an `attention` per tracked face, then `control` when a control loop runs — each with "type",
// "seq" and "t" (the frame's), in that fixed order. The same frames give the same lines.
// Not thread-safe: one frame at a time.
#pragma once

#include <vector>

#include <nlohmann/json.hpp>

#include <minder/core/types.hpp>
#include <minder/server/identity_changes.hpp>

namespace minder::server {

class SessionMessages {
 public:
  // `control`: the control loop's snapshot after this frame, or null without control.
  [[nodiscard]] std::vector<nlohmann::json> on_frame(const core::FrameResult& r, const nlohmann::json& control);

 private:
  IdentityChanges identities_;
};

}  // namespace minder::server
