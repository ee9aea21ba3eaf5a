#include <minder/core/control/state_machine.hpp>

#include <cstdio>

namespace minder::core::control {

const char* to_string(FollowState s) {
  switch (s) {
    case FollowState::idle: return "idle";
    case FollowState::searching: return "searching";
    case FollowState::acquiring: return "acquiring";
    case FollowState::following: return "following";
    case FollowState::lost: return "lost";
  }
  return "idle";
}

void FollowStateMachine::enter(FollowState s, double t) {
  if (s != state_) since_ = t;
  state_ = s;
}

FollowState FollowStateMachine::update(const StateObservation& obs, double t) {
  if (!obs.auto_mode) {
    enter(FollowState::idle, t);
    track_.reset();
    reason_ = obs.idle_reason.value_or("not in auto mode");
    return state_;
  }
  if (obs.target_track) {
    enter(FollowState::following, t);
    track_ = obs.target_track;
    last_seen_ = t;
    reason_ = "master in view (track " + std::to_string(*obs.target_track) + ")";
    return state_;
  }
  if (obs.target_person) {
    enter(FollowState::following, t);
    track_.reset();
    last_seen_ = t;
    reason_ = "master followed by laser (person " + std::to_string(*obs.target_person) + ")";
    return state_;
  }
  if (state_ == FollowState::following && t - last_seen_ < params_.lost_grace_s) {
    reason_ = "master briefly out of view";
    return state_;
  }
  if (state_ == FollowState::following) enter(FollowState::lost, last_seen_);
  if (state_ == FollowState::lost) {
    const double gone = t - last_seen_;
    if (gone < params_.lost_timeout_s) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "master lost %.1f s ago, looking where it left", gone);
      reason_ = buf;
      return state_;
    }
    track_.reset();
    enter(obs.faces > obs.ruled_out ? FollowState::acquiring : FollowState::searching, t);
    reason_ = "master not found again within the lost timeout";
    return state_;
  }
  track_.reset();
  if (obs.faces > obs.ruled_out) {
    enter(FollowState::acquiring, t);
    reason_ = "face in view, identity vote running";
  } else if (obs.faces > 0) {
    // Staring at people who are not the master never finds the master: sweep on past them.
    enter(FollowState::searching, t);
    reason_ = "no face in view is the master";
  } else {
    enter(FollowState::searching, t);
    reason_ = "no face in view";
  }
  return state_;
}

}  // namespace minder::core::control
