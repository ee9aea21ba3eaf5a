// Free-space evidence on generated scans, with the scanner placed by odometry (standing still or
// driving): a person who walks in and stops is confirmed although they never travel the
// confirmation distance; a static pillar and a chair-leg pair, leg-shaped enough to be tracked
// on hits alone, are never confirmed; the memory itself answers only for beams that passed.
#include <minder/core/people/free_space.hpp>
#include <minder/core/people/person_tracker.hpp>
#include <minder/eval/people/simulated_people.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <optional>
#include <tuple>

namespace {

namespace people = minder::core::people;

// A wall-like backdrop: a huge cylinder whose near face is `front_x` ahead (fixed frame), so
// beams through the room end on it.
people::Cylinder backdrop(double front_x) { return {{front_x + 100.0, 0.0}, 100.0}; }

// A standing person's two legs, 0.2 m apart side by side as the scanner sees them.
std::vector<people::Cylinder> legs_at(const Eigen::Vector2d& centre) {
  return {{centre + Eigen::Vector2d(0.0, 0.1), 0.06}, {centre - Eigen::Vector2d(0.0, 0.1), 0.06}};
}

// The scene (fixed frame) seen from `sensor`: the cylinders moved into the sensor frame.
people::PlanarScan render(const people::SimulatedLaser& laser, const std::vector<people::Cylinder>& world,
                          const people::Pose2& sensor, double t) {
  std::vector<people::Cylinder> seen;
  for (const auto& c : world) seen.push_back({sensor.to_sensor(c.centre), c.radius});
  return people::render_cylinders(laser, seen, t);
}

struct Motion {
  const char* name;
  double speed_mps;  // the scanner drives along x at this speed
};

class PeopleFreeSpace : public ::testing::TestWithParam<std::tuple<people::SimulatedLaser, Motion>> {
 protected:
  const people::SimulatedLaser& laser() const { return std::get<0>(GetParam()); }
  double dt() const { return 1.0 / laser().rate_hz; }
  people::Pose2 sensor_at(double t) const { return {std::get<1>(GetParam()).speed_mps * t, 0.0, 0.0}; }

  // Runs `seconds` of the scene given by `world(t)`; returns whether a confirmed track ever came
  // within 0.3 m of `where(t)` (nullptr: any confirmed track at all).
  bool run(people::PersonTracker& tracker, double seconds,
           const std::function<std::vector<people::Cylinder>(double)>& world, bool with_pose,
           const std::function<Eigen::Vector2d(double)>& where = nullptr) const {
    bool confirmed = false;
    for (int k = 0; k * dt() <= seconds; ++k) {
      const double t = k * dt();
      const auto sensor = sensor_at(t);
      tracker.update(render(laser(), world(t), sensor, t), with_pose ? std::optional(sensor) : std::nullopt);
      for (const auto& p : tracker.people()) {
        const Eigen::Vector2d at = with_pose ? p.position : sensor.to_fixed(p.position);
        confirmed |= !where || (at - where(t)).norm() < 0.3;
      }
    }
    return confirmed;
  }
};

TEST_P(PeopleFreeSpace, PersonWhoWalksInAndStopsIsConfirmed) {
  // The floor is empty for 1 s; then a person steps 0.3 m into view (less than the travel the
  // motion rule asks for) and stands for 3 s where the laser saw the backdrop before.
  const Eigen::Vector2d stop{3.0, -0.5};
  const auto person_at = [&](double t) {
    const double walked = std::clamp((t - 1.0) * 0.6, 0.0, 0.3);
    return Eigen::Vector2d(stop + Eigen::Vector2d(0.0, walked - 0.3));
  };
  const auto world = [&](double t) {
    std::vector<people::Cylinder> w{backdrop(5.0)};
    if (t >= 1.0)
      for (const auto& leg : legs_at(person_at(t))) w.push_back(leg);
    return w;
  };
  people::PersonTrackerParams params;
  ASSERT_LT(0.3, params.min_travel_m);
  people::PersonTracker tracker(params);
  EXPECT_TRUE(run(tracker, 4.0, world, true, person_at));
  ASSERT_EQ(tracker.people().size(), 1u);
  EXPECT_LT((tracker.people()[0].position - stop).norm(), 0.15);

  // The evidence is what confirms: a tracker that asks for more free-space hits than it can get
  // reports nobody.
  params.free_hits = 1000;
  people::PersonTracker without(params);
  EXPECT_FALSE(run(without, 4.0, world, true, person_at));
}

TEST_P(PeopleFreeSpace, PillarAndChairLegPairAreNeverConfirmed) {
  // A leg-wide pillar and two chair legs a stride apart, in front of the backdrop, present from
  // the first scan and never seen through from any viewpoint.
  const auto world = [](double) {
    std::vector<people::Cylinder> w{backdrop(5.5), {{3.5, 0.7}, 0.07}};
    for (const double y : {-0.75, -0.45}) w.push_back({{3.2, y}, 0.04});
    return w;
  };
  // Leg-shaped: tracked and confirmed on hits alone when no odometry places the scanner.
  people::PersonTracker hits_only;
  ASSERT_TRUE(run(hits_only, 1.0, world, false));

  people::PersonTracker tracker;
  EXPECT_FALSE(run(tracker, 5.0, world, true));
  EXPECT_FALSE(tracker.tracks().empty()) << "they are tracked, just never confirmed";
}

TEST(PeopleFreeSpaceMemory, CountsOnlyScansWhoseBeamsPassedBeyondThePlace) {
  const auto laser = people::urg04lx();
  people::FreeSpaceParams params;
  people::FreeSpaceMemory memory(params);
  const Eigen::Vector2d place{2.0, 0.0};
  // Backdrop at 4 m: seen through. Then a pillar on the place: blocked.
  for (int k = 0; k < 5; ++k) memory.add(people::render_cylinders(laser, {backdrop(4.0)}, k * 0.5), {});
  EXPECT_EQ(memory.seen_through(place), 5);
  EXPECT_EQ(memory.seen_through({4.5, 0.0}), 0) << "behind the backdrop";
  EXPECT_EQ(memory.seen_through({3.95, 0.0}), 0) << "within the margin of the echoes";

  people::FreeSpaceMemory blocked(params);
  for (int k = 0; k < 5; ++k)
    blocked.add(people::render_cylinders(laser, {backdrop(4.0), {place, 0.05}}, k * 0.5), {});
  EXPECT_EQ(blocked.seen_through(place), 0);
  EXPECT_EQ(blocked.seen_through(place + Eigen::Vector2d(0.0, 0.12)), 0) << "a beam slipping past is not enough";
  EXPECT_EQ(blocked.seen_through(place + Eigen::Vector2d(0.0, 0.5)), 5);

  // No echo is no evidence: a dark object returns none.
  people::FreeSpaceMemory dark(params);
  for (int k = 0; k < 5; ++k) dark.add(people::render_cylinders(laser, {}, k * 0.5), {});
  EXPECT_EQ(dark.seen_through(place), 0);
}

TEST(PeopleFreeSpaceMemory, KeepsScansSpacedAndForgetsOldOnes) {
  const auto laser = people::urg04lx();
  people::FreeSpaceParams params;
  people::FreeSpaceMemory memory(params);
  for (int k = 0; k <= 100; ++k) memory.add(people::render_cylinders(laser, {backdrop(4.0)}, k * 0.1), {});
  // 10 s at 10 Hz, one kept every keep_every_s, none older than memory_s.
  const double kept = params.memory_s / params.keep_every_s;
  EXPECT_LE(static_cast<double>(memory.remembered()), kept + 1.0);
  EXPECT_GE(static_cast<double>(memory.remembered()), kept - 1.0);
  // The pose places each scan: seen from 1 m further back, the place is 1 m further away.
  people::FreeSpaceMemory moved(params);
  moved.add(people::render_cylinders(laser, {backdrop(3.0)}, 0.0), {-1.0, 0.0, 0.0});
  EXPECT_EQ(moved.seen_through({1.5, 0.0}), 1);
  EXPECT_EQ(moved.seen_through({2.5, 0.0}), 0) << "behind the backdrop (its face at x = 2)";
}

INSTANTIATE_TEST_SUITE_P(
    Scanners, PeopleFreeSpace,
    ::testing::Combine(::testing::Values(people::urg04lx(), people::lms200()),
                       ::testing::Values(Motion{"still", 0.0}, Motion{"driving", 0.4})),
    [](const ::testing::TestParamInfo<PeopleFreeSpace::ParamType>& p) {
      return std::get<0>(p.param).name + "_" + std::get<1>(p.param).name;
    });

}  // namespace
