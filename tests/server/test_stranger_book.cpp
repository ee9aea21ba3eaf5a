// StrangerBook on a real gallery file: sightings of the same face join one stranger, another
// face makes another; tracks become sightings only once their vote settled on stranger and only
// when enabled; retention deletes strangers not seen for the period, at start and on demand.
#include <minder/server/strangers/stranger_book.hpp>

#include <minder/core/source/drawn_face.hpp>
#include <minder/server/track_sampler.hpp>

#include "support/face_patterns.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <unistd.h>

namespace {

using namespace minder;
using server::StrangerBook;
using server::StrangerParams;
using Time = std::chrono::system_clock::time_point;

class StrangerBookTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("minder_book_" + std::to_string(::getpid()) + "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    server::EnrolmentParams ep;
    ep.detector.method = core::DetectorMethod::haar;
    enrolment_ = std::make_unique<server::Enrolment>(dir_ / "gallery.sqlite", std::make_shared<core::recognize::ModelHolder>(), ep);
  }
  void TearDown() override {
    enrolment_.reset();
    std::filesystem::remove_all(dir_);
  }
  StrangerParams enabled() const {
    StrangerParams p;
    p.enabled = true;
    return p;
  }
  std::unique_ptr<StrangerBook> book(StrangerParams p) {
    return std::make_unique<StrangerBook>(*enrolment_, p, [this] { return now_.load(); });
  }
  server::gallery::Gallery& gallery() { return enrolment_->gallery(); }

  std::filesystem::path dir_;
  std::unique_ptr<server::Enrolment> enrolment_;
  std::atomic<Time> now_{Time(std::chrono::seconds(1'800'000'000))};
};

std::vector<server::gallery::NewSample> crops_of(int person, int count) {
  std::vector<server::gallery::NewSample> out;
  const cv::Mat face = test::face_pattern(person);
  for (int i = 0; i < count; ++i)
    out.push_back({"\x89PNG-" + std::to_string(person), "image/png", face.clone(), "test"});
  return out;
}

TEST_F(StrangerBookTest, RepeatedSightingsOfOneFaceJoinOneStranger) {
  auto b = book(enabled());
  ASSERT_TRUE(b->submit(crops_of(1, 3)));
  ASSERT_TRUE(b->submit(crops_of(2, 3)));
  ASSERT_TRUE(b->submit(crops_of(1, 3)));
  b->wait_idle();
  const auto strangers = gallery().list_strangers();
  ASSERT_EQ(strangers.size(), 2u);
  const auto& one = strangers[0].times_seen == 2 ? strangers[0] : strangers[1];
  EXPECT_EQ(one.times_seen, 2);
  EXPECT_EQ(one.thumbnails.size(), 6u);
  // After a restart the groups come back from the gallery: face 2 still joins its stranger.
  b.reset();
  auto again = book(enabled());
  again->submit(crops_of(2, 1));
  again->wait_idle();
  const auto after = gallery().list_strangers();
  ASSERT_EQ(after.size(), 2u);
  EXPECT_EQ(after[0].times_seen + after[1].times_seen, 4);
}

TEST_F(StrangerBookTest, AForgottenStrangerTakesNoMoreSightings) {
  auto b = book(enabled());
  b->submit(crops_of(1, 2));
  b->wait_idle();
  const auto first = gallery().list_strangers().at(0).id;
  gallery().delete_stranger(first);
  b->forget({first});
  b->submit(crops_of(1, 2));
  b->wait_idle();
  const auto now = gallery().list_strangers();
  ASSERT_EQ(now.size(), 1u);
  EXPECT_NE(now[0].id, first);
  EXPECT_EQ(now[0].times_seen, 1);
}

TEST_F(StrangerBookTest, RetentionDeletesStrangersNotSeenForThePeriod) {
  StrangerParams p = enabled();
  p.retention_days = 2;
  auto b = book(p);
  b->submit(crops_of(1, 1));
  b->wait_idle();
  now_.store(now_.load() + std::chrono::hours(24));
  b->submit(crops_of(2, 1));
  b->wait_idle();
  now_.store(now_.load() + std::chrono::hours(30));  // face 1 last seen 54 h ago, face 2 30 h ago
  EXPECT_EQ(b->purge_expired().size(), 1u);
  EXPECT_EQ(gallery().list_strangers().size(), 1u);
  b.reset();
  now_.store(now_.load() + std::chrono::hours(24));
  auto restarted = book(p);  // the start-up purge
  restarted->wait_idle();
  EXPECT_TRUE(gallery().list_strangers().empty());
}

// A frame with a drawn face and the track on it, its vote as given.
struct Scene {
  core::Frame frame;
  core::FrameResult result;
};

Scene scene(std::optional<std::int64_t> person, int window) {
  Scene s;
  s.frame.image = cv::Mat(240, 320, CV_8UC3, cv::Scalar(90, 120, 60));
  core::draw_face(s.frame.image, {160, 120}, 110);
  core::Track t;
  t.id = 4;
  t.state = core::TrackState::confirmed;
  t.ellipse = {{160, 120}, {100, 120}, 0};
  t.box = {100, 50, 120, 150};
  t.identity.person_id = person;
  t.identity.window = window;
  s.result.tracks.push_back(t);
  return s;
}

int sightings_after_frames(StrangerBook& b, server::gallery::Gallery& g, const Scene& s, int frames) {
  for (int i = 0; i < frames; ++i) b.on_frame(s.frame, s.result);
  b.wait_idle();
  int n = 0;
  for (const auto& x : g.list_strangers()) n += x.times_seen;
  return n;
}

TEST_F(StrangerBookTest, ATrackBecomesOneSightingOnceItsVoteSettledOnStranger) {
  StrangerParams p = enabled();
  auto b = book(p);
  const int frames = p.crops_per_sighting * server::TrackSampler::kStride * 3;
  EXPECT_EQ(sightings_after_frames(*b, gallery(), scene(std::nullopt, p.vote_window - 1), frames), 0);  // undecided
  EXPECT_EQ(sightings_after_frames(*b, gallery(), scene(7, p.vote_window), frames), 0);               // a person
  EXPECT_EQ(sightings_after_frames(*b, gallery(), scene(std::nullopt, p.vote_window), frames), 1);    // once per track
  const auto stranger = gallery().list_strangers().at(0);
  EXPECT_EQ(static_cast<int>(stranger.thumbnails.size()), p.crops_per_sighting);
}

TEST_F(StrangerBookTest, NothingIsCollectedUnlessEnabled) {
  auto b = book(StrangerParams{});
  EXPECT_EQ(sightings_after_frames(*b, gallery(), scene(std::nullopt, 10), 40), 0);
  b->set_params(enabled());
  EXPECT_EQ(sightings_after_frames(*b, gallery(), scene(std::nullopt, 10), 40), 1);
}

}  // namespace
