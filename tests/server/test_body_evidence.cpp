// Body appearance as identity evidence: BodyEvidence learns torsos under named faces and claims
// them on frames without the faces; PersonIdentities::on_bodies re-confirms, restores or drops a
// laser person's identity by those claims. Drawn frames and generated people.
#include <gtest/gtest.h>

#include <minder/core/people/camera_bearing.hpp>
#include <minder/server/people/body_evidence.hpp>
#include <minder/server/people/person_identities.hpp>

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <numbers>

namespace minder::server {
namespace {

namespace people = core::people;

PersonAt person(int id, double bearing, double range = 2.0) {
  const double a = bearing * std::numbers::pi / 180.0;
  return {id, Eigen::Vector2d(range * std::cos(a), range * std::sin(a))};
}

PersonIdentity ann() { return {11, "ann", core::Role::master, 0.8}; }
PersonIdentity bob() { return {12, "bob", core::Role::known, 0.8}; }

BodyClaim claim(std::int64_t id, double bearing) { return {id, bearing, 0.9}; }

// A person's face box at column `x` (20 px faces) and the frame with their clothes drawn below.
struct Wearer {
  int x;
  cv::Scalar shirt, trousers;
};
cv::Rect2f face_at(int x) { return {static_cast<float>(x - 10), 30.0f, 20.0f, 20.0f}; }
cv::Mat frame(const std::vector<Wearer>& wearers) {
  cv::Mat img(240, 320, CV_8UC3, cv::Scalar(175, 180, 180));
  for (const auto& w : wearers) {
    cv::rectangle(img, cv::Rect(w.x - 25, 50, 50, 70), w.shirt, cv::FILLED);
    cv::rectangle(img, cv::Rect(w.x - 20, 120, 40, 100), w.trousers, cv::FILLED);
  }
  return img;
}

TEST(BodyIdentities, ClaimAtThePersonsBearingReconfirmsTheIdentityBeyondTheFacesHold) {
  PersonIdentities ids({.gate_deg = 10.0, .identity_hold_s = 5.0});
  ids.on_faces({person(1, 10.0)}, {{7, 10.0, ann()}}, 1.0);
  ids.on_faces({person(1, 12.0)}, {}, 4.0);  // the face turned away
  ids.on_bodies({person(1, 12.0)}, {claim(11, 14.0)}, 4.0);
  EXPECT_TRUE(ids.find(1)->body_confirmed_now);
  ids.retain({1}, 8.0);  // past the face's hold, within the body's
  ASSERT_TRUE(ids.find(1)->identity);
  EXPECT_EQ(ids.find(1)->identity->name, "ann");
  ids.retain({1}, 9.5);
  EXPECT_FALSE(ids.find(1)->identity);
}

TEST(BodyIdentities, ClaimOfSomeoneElsesBodyDropsTheIdentity) {
  PersonIdentities ids({.gate_deg = 10.0});
  ids.on_faces({person(1, 0.0)}, {{7, 0.0, ann()}}, 1.0);
  ids.on_faces({person(1, 0.0)}, {}, 2.0);
  ids.on_bodies({person(1, 0.0)}, {claim(12, 3.0)}, 2.0);
  EXPECT_FALSE(ids.find(1)->identity);
}

TEST(BodyIdentities, NewTrackAfterAnOcclusionTakesTheIdentityBackOnlyIfNobodyHoldsIt) {
  PersonIdentities ids({.gate_deg = 10.0});
  ids.on_faces({person(1, 0.0), person(3, 40.0)}, {{7, 0.0, ann()}, {8, 40.0, bob()}}, 1.0);
  ids.retain({3}, 2.0);  // ann's laser track ended behind someone
  ids.on_faces({person(4, 5.0), person(3, 40.0)}, {}, 3.0);
  ids.on_bodies({person(4, 5.0), person(3, 40.0)}, {claim(11, 6.0), claim(12, 5.0)}, 3.0);
  ASSERT_TRUE(ids.find(4)->identity);
  EXPECT_EQ(ids.find(4)->identity->name, "ann");
  EXPECT_EQ(ids.find(4)->identity->role, core::Role::master);
  // bob's body claimed near person 4 as well: person 4 was taken by the first claim, and bob is
  // still held by person 3, so nothing changes for either.
  EXPECT_EQ(ids.find(3)->identity->name, "bob");
}

TEST(BodyIdentities, ABodyGivesTheIdentityBackOnlyToItsLastCarrierOrATrackBornSince) {
  PersonIdentities ids({.gate_deg = 10.0, .stranger_votes = 3});
  const std::vector both{person(1, 0.0), person(2, 30.0)};
  ids.on_faces(both, {{7, 0.0, ann()}}, 1.0);
  // Her face in profile is called a stranger: person 1 no longer carries her identity.
  ids.on_faces(both, {{7, 0.0, std::nullopt, 3}}, 2.0);
  ASSERT_FALSE(ids.find(1)->identity);
  ids.on_faces(both, {}, 2.1);
  // Whom her clothes, at each of two bearings in turn, give her identity to.
  const auto given_to = [&](const std::vector<PersonAt>& people, double first, double second, double t) {
    std::vector<int> out;
    for (const double bearing : {first, second}) {
      ids.on_bodies(people, {claim(11, bearing)}, t += 0.2);
      for (const auto& p : people)
        if (const auto* s = ids.find(p.id); s && s->identity && s->identity->name == "ann") out.push_back(p.id);
    }
    return out;
  };
  // On person 2, tracked apart from her all along (a stranger dressed alike): nobody; then on
  // person 1: hers again.
  EXPECT_EQ(given_to(both, 30.0, 1.0, 2.1), (std::vector<int>{1}));
  // Her track ends behind person 2: person 2 still cannot take her identity, a track born since can.
  ids.retain({2}, 3.0);
  const std::vector later{person(2, 30.0), person(5, 2.0)};
  ids.on_faces(later, {}, 3.1);
  EXPECT_EQ(given_to(later, 30.0, 2.0, 3.1), (std::vector<int>{5}));
  // Both tracks end: of the two born since, the one where person 2 stood is person 2 again.
  ids.retain({}, 4.0);
  const std::vector reborn{person(6, 31.0), person(7, 1.0)};
  ids.on_faces(reborn, {}, 4.1);
  EXPECT_EQ(given_to(reborn, 31.0, 1.0, 4.1), (std::vector<int>{7}));
}

TEST(BodyIdentities, FacesWinAndClaimsOutsideTheGateOrOfUnknownIdentitiesDoNothing) {
  PersonIdentities ids({.gate_deg = 10.0});
  ids.on_faces({person(1, 0.0), person(2, 30.0)}, {{7, 0.0, ann()}}, 1.0);
  ids.on_bodies({person(1, 0.0), person(2, 30.0)}, {claim(12, 1.0), claim(11, 60.0), claim(99, 30.0)}, 1.0);
  EXPECT_EQ(ids.find(1)->identity->name, "ann");  // paired with a face: the body claim is ignored
  EXPECT_FALSE(ids.find(2)->identity);            // 99 was never named by a face
  EXPECT_FALSE(ids.find(2)->body_confirmed_now);
}

TEST(BodyIdentities, AClaimWithinTheGateOfTwoPeopleChangesNoIdentity) {
  PersonIdentities ids({.gate_deg = 10.0});
  ids.on_faces({person(1, 0.0), person(2, 40.0)}, {{7, 0.0, ann()}}, 1.0);
  ids.on_faces({person(1, 0.0), person(2, 6.0)}, {}, 2.0);  // she turned away; someone passes beside her
  ids.on_bodies({person(1, 0.0), person(2, 6.0)}, {claim(11, 1.0)}, 2.0);
  EXPECT_FALSE(ids.find(1)->body_confirmed_now);  // either body could be ann's
  ids.on_bodies({person(1, 0.0), person(2, 6.0)}, {claim(12, 1.0)}, 2.2);
  ASSERT_TRUE(ids.find(1)->identity);  // and either could be bob's
  EXPECT_EQ(ids.find(1)->identity->name, "ann");
  // Ann's track ended; her clothes between two new tracks give her identity to neither.
  ids.retain({}, 3.0);
  ids.on_faces({person(3, -20.0), person(4, -26.0)}, {}, 3.0);
  ids.on_bodies({person(3, -20.0), person(4, -26.0)}, {claim(11, -23.0)}, 3.0);
  EXPECT_FALSE(ids.find(3)->identity);
  EXPECT_FALSE(ids.find(4)->identity);
  // One of them walks clear of the other's bearing: it is hers again.
  ids.on_bodies({person(3, -20.0), person(4, -40.0)}, {claim(11, -21.0)}, 3.2);
  ASSERT_TRUE(ids.find(3)->identity);
  EXPECT_EQ(ids.find(3)->identity->name, "ann");
}

TEST(BodyEvidence, ClaimsTheLearnedBodyWithoutItsFaceAndNotSomeoneElses) {
  const Wearer a{80, {40, 30, 160}, {130, 80, 40}}, b{240, {60, 160, 60}, {30, 30, 30}};
  BodyEvidence evidence;
  for (int i = 0; i < 4; ++i) {
    const auto binned = people::bin_colours(frame({{a.x + i, a.shirt, a.trousers}, {b.x - i, b.shirt, b.trousers}}));
    evidence.learn(binned, {{11, face_at(a.x + i)}, {12, face_at(b.x - i)}});
  }
  ASSERT_TRUE(evidence.knows(11));
  ASSERT_TRUE(evidence.knows(12));
  // They swapped sides with their backs to the robot; the head is panned 10° right.
  const auto binned = people::bin_colours(frame({{b.x, a.shirt, a.trousers}, {a.x, b.shirt, b.trousers}}));
  const people::CameraView camera{320, 48.8, 10.0};
  const auto claims = evidence.claims(binned, camera, {});
  ASSERT_EQ(claims.size(), 2u);
  for (const auto& c : claims) {
    const int column = c.person_id == 11 ? b.x : a.x;
    EXPECT_NEAR(c.bearing_deg, people::camera_bearing_deg(column, 320, 48.8, 10.0), 3.0) << c.person_id;
  }
  // Ann's face in view: only bob's body is looked for.
  const auto with_face = evidence.claims(binned, camera, {{11, face_at(b.x)}});
  ASSERT_EQ(with_face.size(), 1u);
  EXPECT_EQ(with_face[0].person_id, 12);
  // Only a stranger in view: no claim.
  EXPECT_TRUE(evidence.claims(people::bin_colours(frame({{160, {200, 60, 200}, {120, 160, 170}}})), camera, {}).empty());
}

TEST(BodyEvidence, TwoBodiesInTheLearnedClothesClaimNothing) {
  const Wearer a{80, {40, 30, 160}, {130, 80, 40}};
  BodyEvidence evidence;
  for (int i = 0; i < 4; ++i) evidence.learn(people::bin_colours(frame({{a.x + i, a.shirt, a.trousers}})), {{11, face_at(a.x + i)}});
  ASSERT_TRUE(evidence.knows(11));
  const people::CameraView camera{320, 48.8, 0.0};
  // Her back alone: claimed.
  ASSERT_EQ(evidence.claims(people::bin_colours(frame({{200, a.shirt, a.trousers}})), camera, {}).size(), 1u);
  // Her back and a stranger nobody has learned, dressed as she is: either could be hers.
  EXPECT_TRUE(evidence.claims(people::bin_colours(frame({{80, a.shirt, a.trousers}, {240, a.shirt, a.trousers}})), camera, {}).empty());
  // Beside someone in other clothes she is claimed again, at her own bearing.
  const auto beside = evidence.claims(people::bin_colours(frame({{80, a.shirt, a.trousers}, {240, {60, 160, 60}, {30, 30, 30}}})), camera, {});
  ASSERT_EQ(beside.size(), 1u);
  EXPECT_NEAR(beside[0].bearing_deg, people::camera_bearing_deg(80, 320, 48.8, 0.0), 3.0);
}

}  // namespace
}  // namespace minder::server
