// The CLEAR-MOT scoring protocol of the leg-tracker benchmarks, scan by scan.
#include <minder/eval/people/clear_mot.hpp>

#include <gtest/gtest.h>

namespace {

namespace people = minder::core::people;

people::Labelled at(int id, double x, double y) { return {id, {x, y}}; }

TEST(PeopleClearMot, PerfectTracksScoreOneAndTheirDistance) {
  people::ClearMotScore s;
  for (int k = 0; k < 10; ++k) s.add({at(1, 1.0, 0.0), at(2, 3.0, 1.0)}, {at(7, 1.1, 0.0), at(8, 3.0, 1.1)});
  const auto& r = s.result();
  EXPECT_EQ(r.objects, 20);
  EXPECT_EQ(r.matches, 20);
  EXPECT_EQ(r.misses + r.false_positives + r.id_switches, 0);
  EXPECT_DOUBLE_EQ(r.mota(), 1.0);
  EXPECT_NEAR(r.motp_m(), 0.1, 1e-9);
}

TEST(PeopleClearMot, BeyondTheGateIsAMissAndAFalsePositive) {
  people::ClearMotScore s;
  s.add({at(1, 1.0, 0.0)}, {at(7, 1.8, 0.0)});
  EXPECT_EQ(s.result().misses, 1);
  EXPECT_EQ(s.result().false_positives, 1);
  EXPECT_EQ(s.result().matches, 0);
  EXPECT_DOUBLE_EQ(s.result().mota(), -1.0);
}

TEST(PeopleClearMot, NewTrackOnAKnownPersonIsAnIdSwitch) {
  people::ClearMotScore s;
  s.add({at(1, 1.0, 0.0)}, {at(7, 1.0, 0.0)});
  s.add({at(1, 1.0, 0.0)}, {});
  s.add({at(1, 1.0, 0.0)}, {at(9, 1.0, 0.1)});
  const auto& r = s.result();
  EXPECT_EQ(r.matches, 1);
  EXPECT_EQ(r.misses, 1);
  EXPECT_EQ(r.id_switches, 1);
  EXPECT_EQ(r.objects, r.matches + r.misses + r.id_switches);
}

TEST(PeopleClearMot, KeptMatchWinsOverACloserTrack) {
  people::ClearMotScore s;
  s.add({at(1, 1.0, 0.0)}, {at(7, 1.0, 0.0)});
  // Track 8 is closer now, but 7 is still inside the gate: the pairing is kept, 8 is a false positive.
  s.add({at(1, 1.0, 0.0)}, {at(7, 1.5, 0.0), at(8, 1.05, 0.0)});
  EXPECT_EQ(s.result().matches, 2);
  EXPECT_EQ(s.result().id_switches, 0);
  EXPECT_EQ(s.result().false_positives, 1);
}

TEST(PeopleClearMot, TrackJumpingToAnotherPersonIsAnIdSwitch) {
  people::ClearMotScore s;
  s.add({at(1, 1.0, 0.0), at(2, 3.0, 0.0)}, {at(7, 1.0, 0.0), at(8, 3.0, 0.0)});
  s.add({at(1, 1.0, 0.0), at(2, 3.0, 0.0)}, {at(7, 3.0, 0.0)});
  EXPECT_EQ(s.result().id_switches, 1);
  EXPECT_EQ(s.result().misses, 1);
}

}  // namespace
