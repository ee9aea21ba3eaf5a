// The enrolment's retraining with a background: one enrolled person trains with the cohort or
// with strangers seen, and without either says why.
#include <minder/server/enrolment.hpp>

#include "support/face_patterns.hpp"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <filesystem>
#include <unistd.h>

namespace {

namespace rec = minder::core::recognize;
using minder::server::Enrolment;
using minder::server::EnrolmentParams;
using minder::test::face_pattern;
using minder::test::noisy_copy;

std::vector<rec::LabelledFace> people_nobody_enrolled() {
  std::vector<rec::LabelledFace> out;
  for (int person = 0; person < 30; ++person)
    for (int s = 0; s < 2; ++s) out.push_back({noisy_copy(face_pattern(600 + person), s), person});
  return out;
}

struct Outcome {
  std::optional<std::string> error;
  std::shared_ptr<const rec::Recognizer> recognizer;
};

Outcome train_master_alone(EnrolmentParams params, const std::vector<rec::LabelledFace>& seen) {
  const auto db = std::filesystem::temp_directory_path() / ("minder-enrolment-bg-" + std::to_string(::getpid()) + ".sqlite");
  std::filesystem::remove(db);
  auto holder = std::make_shared<rec::ModelHolder>();
  Outcome out;
  {
    Enrolment e(db, holder, std::move(params), [&](const rec::TrainingOutcome& o) { out.error = o.error; });
    const auto master = e.gallery().create_person("master", minder::core::Role::master);
    std::vector<minder::server::gallery::NewSample> samples;
    for (int s = 0; s < 8; ++s) {
      minder::server::gallery::NewSample n;
      n.crop = noisy_copy(face_pattern(3), s);
      std::vector<uchar> png;
      cv::imencode(".png", n.crop, png);
      n.image.assign(png.begin(), png.end());
      n.content_type = "image/png";
      samples.push_back(std::move(n));
    }
    e.gallery().add_samples(master.id, samples);
    if (!seen.empty()) e.set_seen_strangers(seen);
    e.retrain();
    e.wait_idle();
    out.recognizer = holder->load()->recognizer;
  }
  std::filesystem::remove(db);
  return out;
}

void expect_master_named_stranger_refused(const rec::Recognizer& r) {
  EXPECT_TRUE(r.predict(noisy_copy(face_pattern(3), 50)).label);
  EXPECT_FALSE(r.predict(noisy_copy(face_pattern(999), 50)).label);
}

TEST(EnrolmentBackground, OnePersonTrainsWithTheCohort) {
  EnrolmentParams p;
  p.background = people_nobody_enrolled();
  const auto o = train_master_alone(p, {});
  EXPECT_FALSE(o.error) << o.error.value_or("");
  ASSERT_TRUE(o.recognizer);
  expect_master_named_stranger_refused(*o.recognizer);
}

TEST(EnrolmentBackground, OnePersonTrainsWithStrangersSeen) {
  const auto o = train_master_alone(EnrolmentParams{}, people_nobody_enrolled());
  EXPECT_FALSE(o.error) << o.error.value_or("");
  ASSERT_TRUE(o.recognizer);
  expect_master_named_stranger_refused(*o.recognizer);
  EXPECT_EQ(o.recognizer->background().size(), 30u);
}

TEST(EnrolmentBackground, OnePersonWithoutAnyBackgroundSaysWhy) {
  const auto o = train_master_alone(EnrolmentParams{}, {});
  ASSERT_TRUE(o.error);
  EXPECT_NE(o.error->find("recognition.cohort"), std::string::npos) << *o.error;
  EXPECT_FALSE(o.recognizer);
}

}  // namespace
