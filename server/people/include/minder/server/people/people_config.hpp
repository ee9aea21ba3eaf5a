// The "people" config section (schema: server/config/schema/people.json) to PeopleParams.
// Missing keys take the schema defaults. Throws ConfigError naming the dotted key
// ("people.gate_deg") of a wrong type, an out-of-range value or an unknown key. Pure; thread-safe.
#pragma once

#include <nlohmann/json.hpp>

#include <chrono>

namespace minder::server {

struct IdentityParams {
  double gate_deg = 10.0;         // a face and a person whose bearings differ by more are not one
  double identity_hold_s = 300.0; // an identity no face has confirmed for this long is dropped
  // A face at the person's bearing that recognition calls a stranger on at least this many votes
  // drops the identity: fewer would let a returning face's first undecided votes undo the hold,
  // more would keep a name on somebody recognition keeps refusing.
  int stranger_votes = 3;
  // A face's range is judged from its box: a face box is about face_width_m wide. A face and a
  // person whose ranges differ by more than a factor range_ratio_max are not one, at any bearing:
  // the face of someone near whose legs the laser missed is not the person behind them.
  double face_width_m = 0.16;
  double range_ratio_max = 1.6;

  bool operator==(const IdentityParams&) const = default;
};

struct PeopleParams {
  bool enabled = true;            // runs whenever a laser is configured
  IdentityParams identity;
  bool body_appearance = false;   // clothes as identity evidence (body_evidence.hpp)
  double max_rate_hz = 10.0;      // `persons` messages per second at most
  // How often the strand looks for a new scan: well under the fastest scanner's period (10 Hz).
  std::chrono::milliseconds poll_period{20};

  bool operator==(const PeopleParams&) const = default;
};

[[nodiscard]] PeopleParams parse_people_config(const nlohmann::json& people);

}  // namespace minder::server
