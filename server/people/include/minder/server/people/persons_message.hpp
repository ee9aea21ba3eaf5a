// The `persons` stream message and GET /api/v1/persons body: one scan's people in the robot's
// frame with their identities, the leg detections and the scan itself (for a top-down view).
// Pure; thread-safe.
#pragma once

#include <minder/core/people/person_tracker.hpp>
#include <minder/core/people/scan.hpp>
#include <minder/core/people/segments.hpp>
#include <minder/server/people/identity_doubt.hpp>
#include <minder/server/people/person_identities.hpp>

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace minder::server {

struct PersonsFrame {
  std::uint64_t seq = 0;       // the latest processed frame's, as every stream message
  double t = 0.0;
  std::uint64_t scan_seq = 0;  // scans the tracker has taken
  double scan_t = 0.0;         // the scan's time, seconds
  std::string laser;      // "scip2", "lms200" or "sim"
  const core::people::PlanarScan* scan = nullptr;
  const std::vector<Eigen::Vector2d>* legs = nullptr;  // robot frame
  const std::vector<core::people::PersonTrack>* people = nullptr;  // the confirmed tracks
  const PersonIdentities* identities = nullptr;
  const IdentityDoubt* doubt = nullptr;  // null: no identity is in doubt
  double now_s = 0.0;     // on the identities' clock: how long ago an identity was confirmed
};

[[nodiscard]] nlohmann::json persons_message(const PersonsFrame& f);

// The message while no scan has been tracked: `enabled` false when the section turns tracking
// off or no laser is configured.
[[nodiscard]] nlohmann::json no_persons_message(bool tracking);

}  // namespace minder::server
