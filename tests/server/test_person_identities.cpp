// Faces paired with laser people by bearing, and the identity a person carries: taken from a named
// face, held while the face is away, dropped when the track ends, contradicted, confirmed on
// someone else or past its hold. Generated inputs.
#include <gtest/gtest.h>

#include <minder/server/people/person_identities.hpp>

#include <cmath>
#include <numbers>

namespace minder::server {
namespace {

// A person `range` metres away at `bearing` degrees (CCW, robot frame).
PersonAt person(int id, double bearing, double range = 2.0) {
  const double a = bearing * std::numbers::pi / 180.0;
  return {id, Eigen::Vector2d(range * std::cos(a), range * std::sin(a))};
}

PersonIdentity named(std::int64_t id, std::string name, core::Role role = core::Role::known) {
  return {id, std::move(name), role, 0.8};
}

FaceSighting face(int track, double bearing, std::optional<PersonIdentity> who = std::nullopt) {
  return {track, bearing, std::move(who)};
}

TEST(FaceBearing, CentredFaceLiesAlongThePanAndImageRightIsClockwise) {
  const cv::Rect2f centre(300, 100, 40, 40);  // centre x = 320 in a 640-wide frame
  EXPECT_NEAR(face_bearing_deg(centre, 640, 60.0, 0.0), 0.0, 1e-9);
  EXPECT_NEAR(face_bearing_deg(centre, 640, 60.0, 20.0), -20.0, 1e-9);  // head panned right
  const cv::Rect2f right_edge(620, 100, 40, 40);                        // centre x = 640
  EXPECT_NEAR(face_bearing_deg(right_edge, 640, 60.0, 0.0), -30.0, 1e-6);
  const cv::Rect2f left_edge(-20, 100, 40, 40);
  EXPECT_NEAR(face_bearing_deg(left_edge, 640, 60.0, 0.0), 30.0, 1e-6);
}

TEST(FaceRange, AFaceHalfAsWideIsTwiceAsFar) {
  // 60° field of view on 640 columns: focal length 320 / tan 30° ≈ 554 px.
  const double focal = 320.0 / std::tan(std::numbers::pi / 6.0);
  EXPECT_NEAR(face_range_m(cv::Rect2f(0, 0, 80, 80), 640, 60.0, 0.16), 0.16 * focal / 80.0, 1e-9);
  EXPECT_NEAR(face_range_m(cv::Rect2f(0, 0, 40, 40), 640, 60.0, 0.16),
              2.0 * face_range_m(cv::Rect2f(0, 0, 80, 80), 640, 60.0, 0.16), 1e-9);
  EXPECT_EQ(face_range_m(cv::Rect2f(0, 0, 0, 0), 640, 60.0, 0.16), 0.0);
}

TEST(PersonIdentities, AFaceNearerThanThePersonAtItsBearingIsNotThatPerson) {
  // The master stands 1.2 m away and the laser missed their legs; a guest stands 2.9 m away at
  // nearly the same bearing. The master's face must not name the guest.
  PersonIdentities ids({.gate_deg = 10.0, .range_ratio_max = 1.6});
  FaceSighting master = face(7, 2.0, named(11, "ann", core::Role::master));
  master.range_m = 1.2;
  ids.on_faces({person(3, -3.0, 2.9)}, {master}, 1.0);
  EXPECT_EQ(ids.find(3)->face_track, std::nullopt);
  EXPECT_FALSE(ids.find(3)->identity);
  // The guest's own face, at their range, pairs with them; a range within the ratio does too.
  FaceSighting guest = face(8, -2.0, named(12, "bob"));
  guest.range_m = 3.3;
  ids.on_faces({person(3, -3.0, 2.9)}, {guest}, 2.0);
  EXPECT_EQ(ids.find(3)->face_track, 8);
  EXPECT_EQ(ids.find(3)->identity->person_id, 12);
  // Seen together: each face goes to the person at its range, though the master's face is
  // nearer in bearing to the guest's legs.
  ids.on_faces({person(1, 6.0, 1.1), person(3, -3.0, 2.9)}, {master, guest}, 3.0);
  EXPECT_EQ(ids.find(1)->face_track, 7);
  EXPECT_EQ(ids.find(1)->identity->person_id, 11);
  EXPECT_EQ(ids.find(3)->identity->person_id, 12);
}

TEST(PersonIdentities, PairsEachFaceWithThePersonAtItsBearing) {
  PersonIdentities ids({.gate_deg = 10.0});
  ids.on_faces({person(1, 30.0), person(2, -20.0)},
               {face(7, -18.0, named(11, "ann", core::Role::master)), face(8, 33.0, named(12, "bob"))}, 1.0);
  ASSERT_NE(ids.find(1), nullptr);
  ASSERT_NE(ids.find(2), nullptr);
  EXPECT_EQ(ids.find(1)->face_track, 8);
  EXPECT_EQ(ids.find(1)->identity->name, "bob");
  EXPECT_EQ(ids.find(2)->face_track, 7);
  EXPECT_EQ(ids.find(2)->identity->person_id, 11);
  EXPECT_EQ(ids.find(2)->identity->role, core::Role::master);
  EXPECT_TRUE(ids.find(2)->confirmed_now);
}

TEST(PersonIdentities, FaceOutsideTheGatePairsWithNobody) {
  PersonIdentities ids({.gate_deg = 5.0});
  ids.on_faces({person(1, 0.0)}, {face(7, 8.0, named(11, "ann"))}, 1.0);
  EXPECT_EQ(ids.find(1)->face_track, std::nullopt);
  EXPECT_EQ(ids.find(1)->identity, std::nullopt);
}

TEST(PersonIdentities, OneFacePerPersonClosestBearingFirst) {
  PersonIdentities ids({.gate_deg = 10.0});
  // Both faces are within the gate of person 1; the closer one takes it, the other goes to 2.
  ids.on_faces({person(1, 0.0), person(2, 9.0)}, {face(7, 4.0), face(8, 1.0)}, 1.0);
  EXPECT_EQ(ids.find(1)->face_track, 8);
  EXPECT_EQ(ids.find(2)->face_track, 7);
}

TEST(PersonIdentities, AFaceWithinTheGateOfTwoPeopleChangesNoIdentity) {
  PersonIdentities ids({.gate_deg = 10.0});
  ids.on_faces({person(1, 0.0, 1.2), person(2, 30.0)}, {face(7, 0.0, named(11, "ann", core::Role::master))}, 1.0);
  ASSERT_TRUE(ids.find(1)->identity);
  // A stranger's face seen over the master's shoulder, the stranger's legs 4° off: it could be
  // either person's, so it neither drops the master's identity nor names anybody.
  FaceSighting over_shoulder = face(8, 2.0);
  over_shoulder.stranger_votes = 5;
  ids.on_faces({person(1, 0.0, 1.2), person(3, 6.0, 2.2)}, {over_shoulder}, 2.0);
  ASSERT_TRUE(ids.find(1)->identity);
  EXPECT_EQ(ids.find(1)->identity->person_id, 11);
  ids.on_faces({person(1, 0.0, 1.2), person(3, 6.0, 2.2)}, {face(9, 5.0, named(12, "bob"))}, 3.0);
  EXPECT_EQ(ids.find(1)->identity->person_id, 11);
  EXPECT_FALSE(ids.find(3)->identity);
  // Alone in the gate, the same face decides.
  ids.on_faces({person(1, 0.0, 1.2), person(3, 30.0, 2.2)}, {over_shoulder}, 4.0);
  EXPECT_FALSE(ids.find(1)->identity);
}

TEST(PersonIdentities, IdentityIsHeldAfterTheFaceLeavesUntilTheTrackEnds) {
  PersonIdentities ids({.gate_deg = 10.0, .identity_hold_s = 300.0});
  ids.on_faces({person(1, 0.0)}, {face(7, 1.0, named(11, "ann", core::Role::master))}, 1.0);
  // The master turns away: no face any more, and later an undecided face at the bearing.
  for (double t = 1.1; t < 20.0; t += 0.1) {
    ids.on_faces({person(1, 0.0)}, {}, t);
    ids.retain({1}, t);
  }
  ids.on_faces({person(1, 0.0)}, {face(9, 0.0)}, 20.0);
  ASSERT_TRUE(ids.find(1)->identity);
  EXPECT_EQ(ids.find(1)->identity->person_id, 11);
  EXPECT_EQ(ids.find(1)->face_track, 9);
  EXPECT_DOUBLE_EQ(ids.find(1)->confirmed_t, 1.0);
  EXPECT_FALSE(ids.find(1)->confirmed_now);
  ids.retain({}, 21.0);  // the laser track ended
  EXPECT_EQ(ids.find(1), nullptr);
  // A new track at the same place is somebody nobody has seen the face of.
  ids.on_faces({person(2, 0.0)}, {}, 22.0);
  EXPECT_EQ(ids.find(2)->identity, std::nullopt);
}

TEST(PersonIdentities, AnotherNamedFaceAtTheBearingReplacesTheIdentity) {
  PersonIdentities ids({.gate_deg = 10.0});
  ids.on_faces({person(1, 0.0)}, {face(7, 0.0, named(11, "ann", core::Role::master))}, 1.0);
  ids.on_faces({person(1, 0.0)}, {face(8, 2.0, named(12, "bob"))}, 5.0);
  EXPECT_EQ(ids.find(1)->identity->person_id, 12);
  EXPECT_EQ(ids.find(1)->identity->role, core::Role::known);
}

TEST(PersonIdentities, AFaceRecognitionCallsAStrangerDropsTheIdentityOnlyOnEnoughVotes) {
  PersonIdentities ids({.gate_deg = 10.0, .stranger_votes = 3});
  ids.on_faces({person(1, 0.0)}, {face(7, 0.0, named(11, "ann"))}, 1.0);
  FaceSighting doubtful = face(8, 0.0);
  doubtful.stranger_votes = 2;  // a returning face's first votes: not yet a verdict
  ids.on_faces({person(1, 0.0)}, {doubtful}, 2.0);
  EXPECT_EQ(ids.find(1)->identity->person_id, 11);
  doubtful.stranger_votes = 3;
  ids.on_faces({person(1, 0.0)}, {doubtful}, 3.0);
  EXPECT_EQ(ids.find(1)->identity, std::nullopt);
  EXPECT_EQ(ids.find(1)->face_track, 8);
}

TEST(PersonIdentities, AnIdentityConfirmedOnSomeoneElseLeavesTheHolder) {
  PersonIdentities ids({.gate_deg = 10.0});
  ids.on_faces({person(1, 0.0), person(2, 40.0)}, {face(7, 0.0, named(11, "ann", core::Role::master))}, 1.0);
  ids.on_faces({person(1, 0.0), person(2, 40.0)}, {face(8, 41.0, named(11, "ann", core::Role::master))}, 2.0);
  EXPECT_EQ(ids.find(1)->identity, std::nullopt);
  EXPECT_EQ(ids.find(2)->identity->person_id, 11);
}

TEST(PersonIdentities, IdentityNotConfirmedForTheHoldIsDropped) {
  PersonIdentities ids({.gate_deg = 10.0, .identity_hold_s = 5.0});
  ids.on_faces({person(1, 0.0)}, {face(7, 0.0, named(11, "ann"))}, 1.0);
  ids.retain({1}, 5.9);
  EXPECT_TRUE(ids.find(1)->identity);
  ids.retain({1}, 6.1);
  EXPECT_EQ(ids.find(1)->identity, std::nullopt);
}

TEST(PersonIdentities, BearingsWrapAroundBehindTheRobot) {
  PersonIdentities ids({.gate_deg = 10.0});
  ids.on_faces({person(1, 178.0)}, {face(7, -178.0, named(11, "ann"))}, 1.0);
  EXPECT_EQ(ids.find(1)->face_track, 7);
}

}  // namespace
}  // namespace minder::server
