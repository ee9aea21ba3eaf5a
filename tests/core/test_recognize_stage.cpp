#include <minder/core/recognize/recognition_stage.hpp>
#include <minder/core/recognize/retrainer.hpp>

#include "support/face_patterns.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

namespace {

namespace rec = minder::core::recognize;
using minder::core::Frame;
using minder::core::FrameResult;
using minder::core::Role;
using minder::core::Track;


using minder::test::face_pattern;
using minder::test::noisy_copy;

rec::TrainingJob job() {
  rec::TrainingJob j;
  for (int id = 1; id <= 4; ++id)
    for (int m = 0; m < 5; ++m) j.faces.push_back({noisy_copy(face_pattern(id), id * 10 + m), id});
  j.people = {{1, {1, "Ann", Role::master}}, {2, {2, "Bob", Role::known}},
              {3, {3, "Cy", Role::known}}, {4, {4, "Di", Role::known}}};
  return j;
}

std::shared_ptr<rec::ModelHolder> trained_holder() {
  auto holder = std::make_shared<rec::ModelHolder>();
  rec::Retrainer trainer(holder, rec::RecognizerParams{});
  trainer.submit(job());
  trainer.wait_idle();
  return holder;
}

Frame frame_with(int seed) {
  Frame f{static_cast<std::uint64_t>(seed), seed * 0.1, cv::Mat(80, 240, CV_8U, cv::Scalar(128))};
  noisy_copy(face_pattern(1), seed).copyTo(f.image(cv::Rect(10, 10, 46, 56)));
  noisy_copy(face_pattern(2), seed).copyTo(f.image(cv::Rect(100, 10, 46, 56)));
  noisy_copy(face_pattern(99), seed).copyTo(f.image(cv::Rect(180, 10, 46, 56)));
  return f;
}

FrameResult tracks_for(const Frame& f) {
  FrameResult r;
  r.seq = f.seq;
  for (auto [id, x] : {std::pair{1, 10.f}, {2, 100.f}, {3, 180.f}}) {
    Track t;
    t.id = id;
    t.box = {x - 10, 0, 66, 76};  // the reported (head) box around the face
    t.ellipse = {{x + 23, 38}, {46, 56}, 0.f};  // the face the stage crops: its box is x, 10, 46, 56
    t.state = minder::core::TrackState::confirmed;
    r.tracks.push_back(t);
  }
  return r;
}

TEST(Retrainer, StoresATrainedModelOffTheCallingThread) {
  auto holder = std::make_shared<rec::ModelHolder>();
  EXPECT_FALSE(holder->load()->recognizer);
  std::optional<rec::TrainingOutcome> seen;
  rec::Retrainer trainer(holder, rec::RecognizerParams{}, [&](const rec::TrainingOutcome& o) { seen = o; });
  trainer.submit(job());
  trainer.wait_idle();
  ASSERT_TRUE(seen);
  EXPECT_FALSE(seen->error);
  ASSERT_TRUE(holder->load()->recognizer);
  EXPECT_EQ(holder->load()->people.size(), 4u);
}

TEST(Retrainer, OnePersonWithoutABackgroundSaysWhy) {
  auto holder = std::make_shared<rec::ModelHolder>();
  std::optional<rec::TrainingOutcome> seen;
  rec::Retrainer trainer(holder, rec::RecognizerParams{}, [&](const rec::TrainingOutcome& o) { seen = o; });
  auto j = job();
  std::erase_if(j.faces, [](const rec::LabelledFace& f) { return f.label != 1; });
  trainer.submit(j);
  trainer.wait_idle();
  ASSERT_TRUE(seen && seen->error);
  EXPECT_FALSE(holder->load()->recognizer);
}

TEST(RecognitionStage, VotesTracksIntoIdentitiesWithRoles) {
  auto holder = trained_holder();
  rec::RecognitionStage stage(holder, {rec::VoteParams{10, 3}});
  FrameResult r;
  for (int i = 0; i < 4; ++i) {
    const Frame f = frame_with(i);
    r = tracks_for(f);
    stage.process(f, r);
  }
  ASSERT_EQ(r.tracks.size(), 3u);
  EXPECT_EQ(r.tracks[0].identity.person_id, 1);
  EXPECT_EQ(r.tracks[0].identity.name, "Ann");
  EXPECT_EQ(r.tracks[0].identity.role, Role::master);
  EXPECT_EQ(r.tracks[0].identity.votes, 4);
  EXPECT_EQ(r.tracks[0].identity.window, 4);
  EXPECT_DOUBLE_EQ(r.tracks[0].identity.share, 1.0);
  EXPECT_TRUE(r.tracks[0].identity.distance);
  EXPECT_EQ(r.tracks[1].identity.person_id, 2);
  EXPECT_EQ(r.tracks[1].identity.role, Role::known);
  EXPECT_FALSE(r.tracks[2].identity.person_id);  // never enrolled
  EXPECT_EQ(r.tracks[2].identity.role, Role::stranger);
  // Each identity says why: the named within their threshold with a margin to the next person,
  // the stranger refused.
  for (int i = 0; i < 2; ++i) {
    const auto& id = r.tracks[static_cast<std::size_t>(i)].identity;
    ASSERT_TRUE(id.distance && id.threshold && id.margin && id.verdict) << i;
    EXPECT_EQ(*id.verdict, minder::core::MatchVerdict::named);
    EXPECT_LE(*id.distance, *id.threshold);
    EXPECT_GT(*id.margin, 0.0);
  }
  ASSERT_TRUE(r.tracks[2].identity.verdict);
  EXPECT_NE(*r.tracks[2].identity.verdict, minder::core::MatchVerdict::named);

  // A role change arrives as a new snapshot sharing the recogniser; seen on the next frame.
  auto swapped = std::make_shared<rec::RecognitionModel>(*holder->load());
  swapped->people[1].role = Role::known;
  swapped->people[2].role = Role::master;
  holder->store(swapped);
  const Frame f = frame_with(9);
  r = tracks_for(f);
  stage.process(f, r);
  EXPECT_EQ(r.tracks[0].identity.role, Role::known);
  EXPECT_EQ(r.tracks[1].identity.role, Role::master);
}

TEST(RecognitionStage, WithoutAModelEveryoneIsAStranger) {
  rec::RecognitionStage stage(std::make_shared<rec::ModelHolder>());
  const Frame f = frame_with(1);
  FrameResult r = tracks_for(f);
  stage.process(f, r);
  for (const auto& t : r.tracks) {
    EXPECT_FALSE(t.identity.person_id);
    EXPECT_EQ(t.identity.window, 1);
  }
}

}  // namespace
