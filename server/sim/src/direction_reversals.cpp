#include <minder/server/sim/direction_reversals.hpp>

namespace minder::server::sim {

void DirectionReversals::add(double v) {
  const int s = v > dead_ ? 1 : v < -dead_ ? -1 : 0;
  if (s == 0) return;
  if (sign_ != 0 && s != sign_) ++count_;
  sign_ = s;
}

}  // namespace minder::server::sim
