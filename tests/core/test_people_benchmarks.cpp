// The person tracker on the real annotated scans of ../shared/data/laser/leg_tracker_benchmarks:
// the following-outdoors bag, scored with the benchmarks' CLEAR-MOT protocol (0.75 m gate, false
// positives not counted because only the followed person is labelled), against the targets:
// >= 6,100 correct matches, <= 10 identity switches, MOTP <= 0.09 m. Skipped without the data.
#include <minder/eval/people/clear_mot.hpp>
#include <minder/core/people/person_tracker.hpp>
#include <minder/eval/people/scan_log.hpp>

#include <support/shared_data.hpp>

#include <gtest/gtest.h>

namespace {

namespace people = minder::core::people;

TEST(PeopleBenchmarks, FollowingOutdoorsMeetsTheTargets) {
  MINDER_REQUIRE_SHARED_DATA(dir, "laser/leg_tracker_benchmarks/person_following_outdoor_1");
  const auto log = people::load_scan_log(dir);
  ASSERT_EQ(log.scans.size(), 7170u);
  people::PersonTracker tracker;
  people::ClearMotScore score;
  for (const auto& s : log.scans) {
    ASSERT_FALSE(s.sensor) << "this bag has no odometry";
    tracker.update(s.scan, s.sensor);
    std::vector<people::Labelled> tracks;
    for (const auto& t : tracker.people()) tracks.push_back({t.id, t.position});
    score.add(s.people, tracks);
  }
  const auto& r = score.result();
  EXPECT_EQ(r.objects, 6179);
  EXPECT_GE(r.matches, 6100);
  EXPECT_LE(r.id_switches, 10);
  EXPECT_LE(r.motp_m(), 0.09);
}

TEST(PeopleBenchmarks, LoadsTheHallwayBagWithItsOdometry) {
  MINDER_REQUIRE_SHARED_DATA(dir, "laser/leg_tracker_benchmarks/general_tracking_moving_1");
  const auto log = people::load_scan_log(dir);
  ASSERT_EQ(log.scans.size(), 873u);
  std::size_t labels = 0, posed = 0, masked = 0;
  for (const auto& s : log.scans) {
    labels += s.people.size();
    posed += s.sensor.has_value();
    ASSERT_EQ(s.scan.ranges_m.size(), 768u);
    masked += !s.scan.ranges_m[0];
  }
  EXPECT_EQ(labels, 153u);
  EXPECT_EQ(posed, 873u);
  EXPECT_EQ(masked, 873u);  // beams 0-35 are masked (0.000) in every scan
}

}  // namespace
