// TargetPicker on hand-made frames: the robot never moves toward a master track it cannot trust
// on this frame (only predicted, or its face no longer recognised as the master) until the
// identity re-confirms; while acquiring, each unnamed face gets the head for a bounded time and
// is then ruled out.
#include <gtest/gtest.h>

#include <minder/server/control/target_picker.hpp>

namespace minder::server {
namespace {

core::Track track(int id, core::Role role, float x, float size = 40.f) {
  core::Track t;
  t.id = id;
  t.box = cv::Rect2f(x, 100.f, size, size);
  t.state = core::TrackState::confirmed;
  t.identity.role = role;
  return t;
}

core::FrameResult frame(double t, std::vector<core::Track> tracks) {
  core::FrameResult f;
  f.t = t;
  f.width = 320;
  f.height = 240;
  f.tracks = std::move(tracks);
  return f;
}

TEST(TargetPicker, AMasterTrackOnlyPredictedIsHeldNotFollowed) {
  TargetPicker p;
  auto m = track(3, core::Role::master, 140.f);
  EXPECT_EQ(p.pick(frame(0.05, {m}), std::nullopt, false).target->id, 3);
  m.state = core::TrackState::occluded;  // the measured case: the prediction slides onto a passer-by
  const auto c = p.pick(frame(0.10, {m}), std::nullopt, false);
  EXPECT_FALSE(c.target);
  ASSERT_TRUE(c.held);
  EXPECT_EQ(c.held->id, 3);
  EXPECT_FALSE(c.candidate);  // holding: the head does not go looking at other faces either
}

TEST(TargetPicker, AfterAnOcclusionTheMasterReconfirmsBeforeItIsFollowed) {
  TargetPicker p;  // reconfirm_votes 2
  auto m = track(3, core::Role::master, 140.f);
  (void)p.pick(frame(0.05, {m}), std::nullopt, false);
  m.state = core::TrackState::occluded;
  (void)p.pick(frame(0.10, {m}), std::nullopt, false);
  m.state = core::TrackState::confirmed;  // seen again: whose face is in the box now?
  EXPECT_TRUE(p.pick(frame(0.15, {m}), std::nullopt, false).held);
  EXPECT_EQ(p.pick(frame(0.20, {m}), std::nullopt, false).target->id, 3);
}

TEST(TargetPicker, DissentingResultsAtACrossingSuspendTheMasterTrack) {
  TargetPickerParams params;
  params.max_dissent = 2;
  params.reconfirm_votes = 2;
  TargetPicker p(params);
  auto m = track(3, core::Role::master, 140.f);
  const auto passer_by = track(6, core::Role::stranger, 180.f);  // one face width beside the master's
  EXPECT_TRUE(p.pick(frame(0.05, {m, passer_by}), std::nullopt, false).target);
  m.identity.dissent = 1;  // one unrecognised frame is noise: still followed
  EXPECT_TRUE(p.pick(frame(0.10, {m, passer_by}), std::nullopt, false).target);
  m.identity.dissent = 2;  // the vote still says master, the face in the box does not
  EXPECT_TRUE(p.pick(frame(0.15, {m, passer_by}), std::nullopt, false).held);
  m.identity.dissent = 0;
  EXPECT_TRUE(p.pick(frame(0.20, {m, passer_by}), std::nullopt, false).held);
  EXPECT_TRUE(p.pick(frame(0.25, {m, passer_by}), std::nullopt, false).target);
}

TEST(TargetPicker, AMasterBoxThatJumpsIsHeldUntilItReconfirms) {
  TargetPicker p;  // max_box_jump 0.4, reconfirm_votes 2
  auto m = track(3, core::Role::master, 140.f, 40.f);
  EXPECT_TRUE(p.pick(frame(0.05, {m}), std::nullopt, false).target);
  m.box.x += 6.f;  // a walking face: 0.15 widths in a frame
  EXPECT_TRUE(p.pick(frame(0.10, {m}), std::nullopt, false).target);
  // The measured case: for one frame the box sits on a face far behind, a third the size.
  m.box = cv::Rect2f(160.f, 110.f, 14.f, 14.f);
  EXPECT_TRUE(p.pick(frame(0.15, {m}), std::nullopt, false).held);
  m.box = cv::Rect2f(146.f, 100.f, 40.f, 40.f);  // back on the master: a jump again
  EXPECT_TRUE(p.pick(frame(0.20, {m}), std::nullopt, false).held);
  EXPECT_TRUE(p.pick(frame(0.25, {m}), std::nullopt, false).held);  // one agreeing result
  EXPECT_TRUE(p.pick(frame(0.30, {m}), std::nullopt, false).target);
  m.box.x += 40.f;  // a leap of a face width, same size
  EXPECT_TRUE(p.pick(frame(0.35, {m}), std::nullopt, false).held);
}

TEST(TargetPicker, AFaceAloneIsNotHeldForBeingBrieflyUnrecognised) {
  // Nobody near the master's face: no swap is possible, and a small face misses a few results
  // in a row. Holding for that let the master walk out of recognition range.
  TargetPicker p;
  auto m = track(3, core::Role::master, 140.f);
  const auto far_away = track(6, core::Role::stranger, 10.f);
  m.identity.dissent = 4;
  EXPECT_TRUE(p.pick(frame(0.05, {m, far_away}), std::nullopt, false).target);
}

TEST(TargetPicker, ATrackTheVoteNamesMasterIsFollowedAtOnce) {
  TargetPicker p;
  auto t = track(5, core::Role::stranger, 140.f);
  t.identity.dissent = 3;  // master results against the stranger answer, before the vote turned
  EXPECT_FALSE(p.pick(frame(0.05, {t}), std::nullopt, false).target);
  t.identity.role = core::Role::master;
  t.identity.dissent = 0;
  EXPECT_EQ(p.pick(frame(0.10, {t}), std::nullopt, false).target->id, 5);
}

TEST(TargetPicker, AcquiringLooksAtEachFaceInTurnThenRulesItOut) {
  TargetPickerParams params;
  params.acquire_look_s = 0.5;
  TargetPicker p(params);
  const auto big = track(1, core::Role::stranger, 40.f, 50.f), small = track(2, core::Role::known, 220.f, 30.f);
  double t = 0.0;
  std::vector<int> looked;
  TargetChoice c;
  for (int i = 0; i < 40; ++i) {
    c = p.pick(frame(t += 0.05, {big, small}), std::nullopt, false);
    EXPECT_FALSE(c.target);
    EXPECT_EQ(c.faces, 2);
    if (c.candidate && (looked.empty() || looked.back() != c.candidate->id)) looked.push_back(c.candidate->id);
  }
  EXPECT_EQ(looked, (std::vector<int>{1, 2}));  // the larger first, each once
  EXPECT_FALSE(c.candidate);
  EXPECT_EQ(c.ruled_out, 2);
  // A new face is judged in its turn.
  c = p.pick(frame(t += 0.05, {big, small, track(4, core::Role::stranger, 150.f)}), std::nullopt, false);
  ASSERT_TRUE(c.candidate);
  EXPECT_EQ(c.candidate->id, 4);
  EXPECT_EQ(c.ruled_out, 2);
}

TEST(TargetPicker, TheDesignatedTrackIsFollowedOnlyWhenSeen) {
  TargetPicker p;
  auto s = track(8, core::Role::stranger, 140.f);
  const auto m = track(3, core::Role::master, 40.f);
  EXPECT_EQ(p.pick(frame(0.05, {m, s}), 8, false).target->id, 8);
  s.state = core::TrackState::occluded;
  const auto c = p.pick(frame(0.10, {m, s}), 8, false);
  EXPECT_FALSE(c.target);
  EXPECT_EQ(c.held->id, 8);
}

}  // namespace
}  // namespace minder::server
