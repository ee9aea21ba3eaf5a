// DirectionReversals — how often a commanded speed changes direction, as `minder-eval follow`
// counts PTZ and wheel reversals: a reversal is a change of sign between two non-zero commands;
// commands within ±dead of zero are no motion and do not end a direction, so +, 0, + is no
// reversal and +, 0, − is one. Not thread-safe: one owner.
#pragma once

namespace minder::server::sim {

class DirectionReversals {
 public:
  explicit DirectionReversals(double dead = 0.0) : dead_(dead) {}
  void add(double command);
  [[nodiscard]] int count() const { return count_; }

 private:
  double dead_;
  int sign_ = 0;  // of the last non-zero command
  int count_ = 0;
};

}  // namespace minder::server::sim
