// The person tracker on generated scans: a walking person becomes one confirmed track, two
// people crossing keep their ids, furniture never becomes a person, a track dies after its
// person is gone; on both configured scanners at their rates.
#include <minder/core/people/person_tracker.hpp>
#include <minder/eval/people/simulated_people.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <optional>

namespace {

namespace people = minder::core::people;

// A person at `centre` walking along `heading` (unit) at `speed`: two legs swinging.
std::vector<people::Cylinder> person(const Eigen::Vector2d& centre, const Eigen::Vector2d& heading, double t,
                                     double speed) {
  const Eigen::Vector2d side{-heading.y(), heading.x()};
  const double swing = speed > 0 ? 0.2 * std::sin(2.0 * M_PI * speed / 1.3 * t) : 0.0;
  return {{centre + 0.09 * side + swing * heading, 0.06}, {centre - 0.09 * side - swing * heading, 0.06}};
}

std::vector<people::Cylinder> table(const Eigen::Vector2d& centre) {
  std::vector<people::Cylinder> legs;
  for (const double dx : {-0.6, 0.6})
    for (const double dy : {-0.35, 0.35}) legs.push_back({centre + Eigen::Vector2d(dx, dy), 0.03});
  return legs;
}

const people::PersonTrack* nearest(const std::vector<people::PersonTrack>& tracks, const Eigen::Vector2d& p) {
  const people::PersonTrack* best = nullptr;
  for (const auto& t : tracks)
    if (!best || (t.position - p).norm() < (best->position - p).norm()) best = &t;
  return best;
}

class PeopleTracker : public ::testing::TestWithParam<people::SimulatedLaser> {
 protected:
  double dt() const { return 1.0 / GetParam().rate_hz; }
  int scans_for(double seconds) const { return static_cast<int>(seconds * GetParam().rate_hz); }
};

TEST_P(PeopleTracker, WalkingPersonIsOneConfirmedTrackWithItsVelocity) {
  people::PersonTracker tracker;
  const Eigen::Vector2d start{2.0, -1.5}, heading{0.0, 1.0};
  Eigen::Vector2d at = start;
  for (int k = 0; k < scans_for(3.0); ++k) {
    const double t = k * dt();
    at = start + heading * 1.0 * t;
    tracker.update(people::render_cylinders(GetParam(), person(at, heading, t, 1.0), t));
  }
  const auto found = tracker.people();
  ASSERT_EQ(found.size(), 1u);
  EXPECT_LT((found[0].position - at).norm(), 0.15);
  EXPECT_NEAR(found[0].velocity.y(), 1.0, 0.3);
  EXPECT_NEAR(found[0].velocity.x(), 0.0, 0.3);
}

TEST_P(PeopleTracker, TwoLegsMakeOnePersonBetweenThem) {
  people::PersonTracker tracker;
  const Eigen::Vector2d centre{2.5, 0.5};
  for (int k = 0; k < scans_for(1.0); ++k)
    tracker.update(people::render_cylinders(GetParam(), person(centre, {1.0, 0.0}, 0.0, 0.0), k * dt()));
  const auto found = tracker.people();
  ASSERT_EQ(found.size(), 1u);
  EXPECT_LT((found[0].position - centre).norm(), 0.08);
}

TEST_P(PeopleTracker, CrossingPeopleKeepTheirIds) {
  people::PersonTracker tracker;
  // A walks left to right, B right to left, 0.5 m further away: they pass each other at t = 2 s,
  // B briefly hidden behind A.
  const auto a_at = [](double t) { return Eigen::Vector2d(2.0, -2.0 + 1.0 * t); };
  const auto b_at = [](double t) { return Eigen::Vector2d(2.5, 2.0 - 1.0 * t); };
  std::optional<int> id_a, id_b;
  for (int k = 0; k < scans_for(4.0); ++k) {
    const double t = k * dt();
    auto scene = person(a_at(t), {0.0, 1.0}, t, 1.0);
    for (const auto& c : person(b_at(t), {0.0, -1.0}, t + 0.3, 1.0)) scene.push_back(c);
    tracker.update(people::render_cylinders(GetParam(), scene, t));
    if (t > 0.8 && !id_a) {
      const auto found = tracker.people();
      ASSERT_EQ(found.size(), 2u);
      id_a = nearest(found, a_at(t))->id;
      id_b = nearest(found, b_at(t))->id;
      ASSERT_NE(*id_a, *id_b);
    }
  }
  const double end = (scans_for(4.0) - 1) * dt();
  const auto found = tracker.people();
  ASSERT_TRUE(id_a && id_b);
  const auto* a = nearest(found, a_at(end));
  const auto* b = nearest(found, b_at(end));
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->id, *id_a);
  EXPECT_EQ(b->id, *id_b);
  EXPECT_LT((a->position - a_at(end)).norm(), 0.3);
  EXPECT_LT((b->position - b_at(end)).norm(), 0.3);
}

TEST_P(PeopleTracker, TableAndChairLegsAreNotPeople) {
  people::PersonTracker tracker;
  auto scene = table({2.5, 0.0});
  for (const double dx : {-0.21, 0.21})
    for (const double dy : {-0.21, 0.21}) scene.push_back({Eigen::Vector2d(1.5 + dx, 1.2 + dy), 0.015});
  for (int k = 0; k < scans_for(5.0); ++k) {
    tracker.update(people::render_cylinders(GetParam(), scene, k * dt()));
    ASSERT_TRUE(tracker.people().empty()) << "scan " << k;
  }
}

TEST_P(PeopleTracker, TrackDiesAfterItsPersonIsGone) {
  people::PersonTrackerParams params;
  people::PersonTracker tracker(params);
  int k = 0;
  for (; k < scans_for(2.0); ++k)
    tracker.update(people::render_cylinders(GetParam(), person({2.0, 0.0}, {1.0, 0.0}, 0.0, 0.0), k * dt()));
  ASSERT_EQ(tracker.people().size(), 1u);
  const double gone_at = k * dt();
  for (; k * dt() <= gone_at + params.max_coast_s + 2.0 * dt(); ++k)
    tracker.update(people::render_cylinders(GetParam(), {}, k * dt()));
  EXPECT_TRUE(tracker.tracks().empty());
}

INSTANTIATE_TEST_SUITE_P(Scanners, PeopleTracker, ::testing::Values(people::urg04lx(), people::lms200()),
                         [](const ::testing::TestParamInfo<people::SimulatedLaser>& p) { return p.param.name; });

}  // namespace
