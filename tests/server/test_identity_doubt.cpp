// A carried identity is in doubt once its person's track went unseen with another person inside
// the tracker's leg gate, or once its clothes are claimed on someone else, until a face confirms
// it again, or the person's clothes do at a bearing only that person's fits; people without an
// identity are never in doubt. Generated inputs.
#include <gtest/gtest.h>

#include <minder/server/people/body_evidence.hpp>
#include <minder/server/people/identity_doubt.hpp>

namespace minder::server {
namespace {

core::people::PersonTrack track(int id, double x, double y, int legs_seen) {
  core::people::PersonTrack t;
  t.id = id;
  t.state = core::people::TrackState::confirmed;
  t.position = {x, y};
  t.legs_seen = legs_seen;
  return t;
}

std::vector<PersonAt> at(const std::vector<core::people::PersonTrack>& people) {
  std::vector<PersonAt> out;
  for (const auto& p : people) out.push_back({p.id, p.position});
  return out;
}

struct Scene {
  PersonIdentities ids{IdentityParams{.gate_deg = 10.0}};
  IdentityDoubt doubt{0.55};
  // Person 1 named master by its face at t = 1.
  Scene() {
    const std::vector people{track(1, 2.0, 0.0, 2)};
    ids.on_faces(at(people), {{7, 0.0, PersonIdentity{11, "ann", core::Role::master, 0.9}}}, 1.0);
    ids.on_faces(at(people), {}, 1.1);  // the face has gone
  }
  void scan(const std::vector<core::people::PersonTrack>& people, double t,
            const std::vector<FaceSighting>& faces = {}) {
    ids.on_faces(at(people), faces, t);
    doubt.on_scan(people, ids);
  }
  // A frame whose body claims are `claims`, then a scan.
  void claimed(const std::vector<core::people::PersonTrack>& people, const std::vector<BodyClaim>& claims, double t) {
    ids.on_bodies(at(people), claims, t);
    scan(people, t);
  }
};

TEST(IdentityDoubt, AnUnseenTrackWithSomeoneInsideTheGateIsInDoubtUntilAFaceConfirmsIt) {
  Scene s;
  s.scan({track(1, 2.0, 0.0, 2), track(2, 2.0, 0.4, 2)}, 2.0);  // close, but its own legs seen
  EXPECT_FALSE(s.doubt.in_doubt(1));
  s.scan({track(1, 2.0, 0.0, 0), track(2, 2.0, 1.0, 2)}, 2.1);  // hidden, nobody within the gate
  EXPECT_FALSE(s.doubt.in_doubt(1));
  s.scan({track(1, 2.0, 0.0, 0), track(2, 1.8, 0.3, 2)}, 2.2);  // hidden with someone within it
  EXPECT_TRUE(s.doubt.in_doubt(1));
  EXPECT_FALSE(s.doubt.in_doubt(2));  // no identity to doubt
  s.scan({track(1, 2.5, 0.0, 2), track(2, 1.0, 1.5, 2)}, 2.5);  // apart and seen again: still in doubt
  EXPECT_TRUE(s.doubt.in_doubt(1));
  s.scan({track(1, 2.5, 0.0, 2), track(2, 1.0, 1.5, 2)}, 3.0, {{8, 0.0, PersonIdentity{11, "ann", core::Role::master, 0.9}}});
  EXPECT_FALSE(s.doubt.in_doubt(1));
}

TEST(IdentityDoubt, TheMastersBackEndsTheDoubtOnceNoOtherPersonsBearingFitsIt) {
  Scene s;
  s.scan({track(1, 2.0, 0.0, 0), track(2, 1.8, 0.3, 2)}, 2.0);  // the crossing: hidden, someone within the gate
  ASSERT_TRUE(s.doubt.in_doubt(1));
  // Her clothes at her bearing while the other is still within the bearing gate of them: either
  // body could be hers, so the doubt stays.
  const std::vector crossing{track(1, 2.0, 0.0, 2), track(2, 1.8, 0.3, 2)};
  s.claimed(crossing, {{11, 1.0, 0.9}}, 2.1);
  EXPECT_TRUE(s.doubt.in_doubt(1));
  // Apart: the clothes at her bearing are hers, no face needed.
  const std::vector apart{track(1, 2.5, 0.0, 2), track(2, 1.0, 1.5, 2)};
  s.scan(apart, 2.5);
  ASSERT_TRUE(s.doubt.in_doubt(1));
  s.claimed(apart, {{11, 1.0, 0.9}}, 2.6);
  EXPECT_FALSE(s.doubt.in_doubt(1));
  EXPECT_EQ(s.ids.find(1)->identity->name, "ann");
}

TEST(IdentityDoubt, TheIdentitysClothesOnSomeoneElsePutItsCarrierInDoubt) {
  Scene s;
  // Person 1 carries ann and sees its legs: the tracker may still have taken a guest's legs
  // for hers as they passed. Ann's clothes are at person 2's bearing.
  const std::vector people{track(1, 2.0, 0.0, 2), track(2, 1.5, 1.3, 2)};
  s.scan(people, 1.9);
  ASSERT_FALSE(s.doubt.in_doubt(1));
  s.claimed(people, {{11, 41.0, 0.9}}, 2.0);
  EXPECT_TRUE(s.doubt.in_doubt(1));
  EXPECT_FALSE(s.ids.find(2)->identity);  // and nobody is given her identity while person 1 carries it
  // Her clothes at person 1's bearing again: the doubt ends.
  s.claimed(people, {{11, 1.0, 0.9}}, 2.2);
  EXPECT_FALSE(s.doubt.in_doubt(1));
  // A face naming her on person 1 outweighs her clothes elsewhere on the same frame.
  s.ids.on_faces(at(people), {{8, 0.0, PersonIdentity{11, "ann", core::Role::master, 0.9}}}, 2.4);
  s.ids.on_bodies(at(people), {{11, 41.0, 0.9}}, 2.4);
  s.doubt.on_scan(people, s.ids);
  EXPECT_FALSE(s.doubt.in_doubt(1));
}

TEST(IdentityDoubt, EndsWithTheTrack) {
  Scene s;
  s.scan({track(1, 2.0, 0.0, 0), track(2, 1.8, 0.3, 2)}, 2.0);
  ASSERT_TRUE(s.doubt.in_doubt(1));
  s.scan({track(2, 1.8, 0.3, 2)}, 2.1);
  EXPECT_FALSE(s.doubt.in_doubt(1));
}

}  // namespace
}  // namespace minder::server
