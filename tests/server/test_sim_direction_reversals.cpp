// How `minder-eval follow` counts direction reversals of the PTZ and wheel commands.
#include <gtest/gtest.h>

#include <minder/server/sim/direction_reversals.hpp>

namespace minder::server::sim {
namespace {

int count_of(std::initializer_list<double> commands, double dead = 0.0) {
  DirectionReversals r(dead);
  for (double v : commands) r.add(v);
  return r.count();
}

TEST(DirectionReversals, OnlySignChangesCount) {
  EXPECT_EQ(count_of({1.0, 2.0, 0.5}), 0);
  EXPECT_EQ(count_of({1.0, 0.0, 0.0, 1.0}), 0);  // to zero and back: the same direction
  EXPECT_EQ(count_of({1.0, 0.0, -1.0}), 1);      // through zero to the other side: one
  EXPECT_EQ(count_of({1.0, -1.0, 1.0, -1.0}), 3);
  EXPECT_EQ(count_of({0.0, -1.0, 0.0}), 0);      // starting is not reversing
}

TEST(DirectionReversals, ADeadZoneIsStandingStill) {
  EXPECT_EQ(count_of({0.5, -0.01, 0.5}, 0.02), 0);
  EXPECT_EQ(count_of({0.5, -0.03, 0.5}, 0.02), 2);
}

}  // namespace
}  // namespace minder::server::sim
