// Whether the identity a laser person carries may have passed to someone else. The tracker can
// hand one person's track to another only when the track takes the other's legs, which it can
// when the other is inside its leg gate; while a track sees its own legs it keeps them. So a
// person whose track took no leg on a scan (hidden, or between echoes) while another person was
// within the gate of it may carry the wrong identity from then on. That identity is in doubt
// until a face at the person's bearing confirms it again (PersonIdentityState::confirmed_now) or
// the person's clothes do (body_confirmed_now: a body claim that only this person's bearing
// fits, PersonIdentities::on_bodies, of clothes no other body in view rivals, BodyEvidence), or
// it is dropped. The identity's clothes claimed on another person (body_seen_elsewhere) put it
// in doubt as well, legs seen or not: a track that passed to someone stepping close past the
// person sees legs all along. People without an identity are never in doubt. A master who walks
// on without turning round re-confirms by the back only.
// Pure state; not thread-safe; deterministic.
#pragma once

#include <minder/core/people/person_tracker.hpp>
#include <minder/server/people/person_identities.hpp>

#include <set>
#include <vector>

namespace minder::server {

class IdentityDoubt {
 public:
  // `swap_gate_m`: the tracker's leg gate (PersonTrackerParams::leg_gate_m).
  explicit IdentityDoubt(double swap_gate_m) : gate_m_(swap_gate_m) {}

  // After each tracked scan: its confirmed people and their identities now.
  void on_scan(const std::vector<core::people::PersonTrack>& people, const PersonIdentities& identities);
  [[nodiscard]] bool in_doubt(int person_id) const { return doubted_.count(person_id) > 0; }

 private:
  double gate_m_;
  std::set<int> doubted_;
};

}  // namespace minder::server
