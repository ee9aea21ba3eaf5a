// The follow behaviour's state machine, one update per processed frame:
//   idle       not in auto mode (manual, stopped, e-stop) — nothing moves by itself;
//   searching  no face in view, or only faces already judged not to be the master: slow pan sweep;
//   acquiring  a face is in view that has not been judged yet (identity vote running);
//   following  the master (or the designated track) is in view, or the laser tracks the master's person;
//   lost       the master left the view: hold position, look where it left;
//   → searching after `lost_timeout_s` in lost.
// Every update gives a human-readable reason. Not thread-safe: one owner.
#pragma once

#include <optional>
#include <string>

namespace minder::core::control {

enum class FollowState { idle, searching, acquiring, following, lost };

[[nodiscard]] const char* to_string(FollowState s);

struct StateMachineParams {
  double lost_timeout_s = 4.0;
  double lost_grace_s = 0.4;  // a target missing for less than this is still followed

  bool operator==(const StateMachineParams&) const = default;
};

struct StateObservation {
  bool auto_mode = true;
  std::optional<std::string> idle_reason;  // why not auto (when auto_mode is false)
  int faces = 0;                           // live tracks in view
  int ruled_out = 0;                       // of those, judged not to be the master (0..faces)
  std::optional<int> target_track;         // the master's track on this frame
  std::optional<int> target_person;        // with no such track: the master's laser person on this frame
};

class FollowStateMachine {
 public:
  explicit FollowStateMachine(StateMachineParams p = {}) : params_(p) {}

  FollowState update(const StateObservation& obs, double t);
  [[nodiscard]] FollowState state() const { return state_; }
  [[nodiscard]] const std::string& reason() const { return reason_; }
  [[nodiscard]] std::optional<int> target_track() const { return track_; }  // in following / lost
  [[nodiscard]] double since() const { return since_; }                     // entry time of state()

 private:
  void enter(FollowState s, double t);

  StateMachineParams params_;
  FollowState state_ = FollowState::idle;
  std::string reason_ = "starting";
  std::optional<int> track_;
  double since_ = 0.0;
  double last_seen_ = 0.0;
};

}  // namespace minder::core::control
