// The perception core as minderd builds it (build_pipeline), run on the same frames with one and
// with two OpenCV threads: every frame's detections, tracks (boxes, velocities, states, ids,
// identities) and attention outputs must be identical, bit for bit. Two threads spread the
// region scans, the tracker steps, the recognitions and the landmark fits of a frame over
// workers; results must not depend on which worker ran what.
// Frames: eight drawn faces (core/source/drawn_face.hpp) drifting over a textured 640x480 frame.
#include <minder/core/recognize/recognizer.hpp>
#include <minder/core/source/drawn_face.hpp>
#include <minder/server/config/config.hpp>
#include <minder/server/pipeline_factory.hpp>

#include "support/face_patterns.hpp"
#include "support/opencv_threads.hpp"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

namespace {

namespace core = minder::core;
namespace rec = minder::core::recognize;
using nlohmann::json;

cv::Mat frame(int k) {
  cv::Mat img(480, 640, CV_8UC3);
  cv::RNG rng(3);
  rng.fill(img, cv::RNG::UNIFORM, 60, 110);
  cv::GaussianBlur(img, img, {0, 0}, 3.0);
  for (int i = 0; i < 8; ++i) {
    const int dx = (i % 3 - 1) * k, dy = (i % 2 == 0 ? 1 : -1) * k / 2;
    core::draw_face(img, {80 + 160 * (i % 4) + dx, 130 + 220 * (i / 4) + dy}, 72);
  }
  return img;
}

std::shared_ptr<const rec::RecognitionModel> gallery(const minder::server::Config& config) {
  std::vector<rec::LabelledFace> faces;
  auto model = std::make_shared<rec::RecognitionModel>();
  const char* names[] = {"Ann", "Bob", "Cy", "Di"};
  for (int id = 1; id <= 4; ++id) {
    model->people[id] = rec::Person{id, names[id - 1], id == 1 ? core::Role::master : core::Role::known};
    for (int m = 0; m < 5; ++m) faces.push_back({minder::test::noisy_copy(minder::test::face_pattern(id), id * 10 + m), id});
  }
  model->recognizer =
      rec::Recognizer::train(config.recognition.recognizer, faces);
  return model;
}

std::vector<core::FrameResult> run(int threads, const json& user, int frames) {
  const minder::test::OpenCvThreads scope(threads);
  const minder::server::Config config = minder::server::read_config(user);
  // The landmark model (dlib's, 100 MB) is loaded once for every run: it keeps no state.
  static minder::server::PipelineServices shared;
  minder::server::PipelineServices services;  // its own gallery and object registry
  services.landmarks = shared.landmarks;
  services.landmarks_params = shared.landmarks_params;
  services.models->store(gallery(config));
  core::Pipeline pipeline = minder::server::build_pipeline(config, services);
  shared.landmarks = services.landmarks;
  shared.landmarks_params = services.landmarks_params;
  std::vector<core::FrameResult> out;
  for (int k = 0; k < frames; ++k) out.push_back(pipeline.run(core::Frame{static_cast<std::uint64_t>(k), k / 30.0, frame(k)}));
  return out;
}

void expect_identical(const core::FrameResult& a, const core::FrameResult& b) {
  EXPECT_TRUE(a.errors.empty() && b.errors.empty());
  ASSERT_EQ(a.detections.size(), b.detections.size());
  for (std::size_t i = 0; i < a.detections.size(); ++i) {
    EXPECT_EQ(a.detections[i].box, b.detections[i].box);
    EXPECT_EQ(a.detections[i].score, b.detections[i].score);
  }
  ASSERT_EQ(a.tracks.size(), b.tracks.size());
  for (std::size_t i = 0; i < a.tracks.size(); ++i) {
    const core::Track &s = a.tracks[i], &t = b.tracks[i];
    EXPECT_EQ(s.id, t.id);
    EXPECT_EQ(s.state, t.state);
    EXPECT_EQ(s.box, t.box);
    EXPECT_EQ(s.velocity, t.velocity);
    EXPECT_EQ(s.score, t.score);
    EXPECT_EQ(s.identity.person_id, t.identity.person_id);
    EXPECT_EQ(s.identity.votes, t.identity.votes);
    EXPECT_EQ(s.identity.distance, t.identity.distance);
  }
  ASSERT_EQ(a.attention.size(), b.attention.size());
  for (std::size_t i = 0; i < a.attention.size(); ++i) {
    EXPECT_EQ(a.attention[i].track_id, b.attention[i].track_id);
    EXPECT_EQ(a.attention[i].yaw_deg, b.attention[i].yaw_deg);
    EXPECT_EQ(a.attention[i].pitch_deg, b.attention[i].pitch_deg);
    EXPECT_EQ(a.attention[i].confidence, b.attention[i].confidence);
    EXPECT_EQ(a.attention[i].target.has_value(), b.attention[i].target.has_value());
  }
}

void expect_same_with_one_and_two_threads(const json& user, int frames) {
  const auto one = run(1, user, frames);
  const auto two = run(2, user, frames);
  ASSERT_EQ(one.size(), two.size());
  for (std::size_t k = 0; k < one.size(); ++k) {
    SCOPED_TRACE("frame " + std::to_string(k));
    expect_identical(one[k], two[k]);
  }
  // Not a comparison of empty results: the faces were tracked, recognised and posed.
  std::size_t tracked = 0, recognised = 0;
  for (const auto& t : one.back().tracks) {
    tracked += t.state == core::TrackState::confirmed ? 1 : 0;
    recognised += t.identity.distance ? 1 : 0;
  }
  EXPECT_GE(tracked, 6u);
  EXPECT_GE(recognised, 6u);
  EXPECT_GE(one.back().attention.size(), 6u);
}

}  // namespace

TEST(PipelineThreads, DefaultConfigGivesIdenticalResultsOnOneAndTwoThreads) {
  expect_same_with_one_and_two_threads(json::object(), 16);
}

TEST(PipelineThreads, FastScheduleGivesIdenticalResultsOnOneAndTwoThreads) {
  // bench/fast_profile.json with four windows per region frame, so region scans run in parallel.
  expect_same_with_one_and_two_threads(
      {{"tracker",
        {{"working_width", 320}, {"region_detect_interval", 2}, {"full_detect_interval", 30},
         {"region_detect_max_tracks", 4}, {"full_detect_slices", 4}, {"region_size_ratio", 1.8}}},
       {"attention", {{"fit_budget", 2}, {"fit_interval", 2}}}},
      30);
}
