// Recognition against a background cohort: one enrolled person is enough, strangers are refused
// at every gallery size, and the model keeps its background through serialisation.
#include <minder/core/recognize/cohort.hpp>
#include <minder/core/recognize/recognizer.hpp>
#include <minder/core/recognize/retrainer.hpp>

#include "support/face_patterns.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

namespace {

namespace rec = minder::core::recognize;
using minder::test::face_pattern;
using minder::test::noisy_copy;

constexpr int kSamples = 8;

std::vector<rec::LabelledFace> samples_of(int person, int count = kSamples, int first_seed = 0) {
  std::vector<rec::LabelledFace> out;
  for (int s = 0; s < count; ++s) out.push_back({noisy_copy(face_pattern(person), first_seed + s), person});
  return out;
}

// People nobody enrolls, two photos each.
std::vector<rec::LabelledFace> background() {
  std::vector<rec::LabelledFace> out;
  for (int person = 500; person < 540; ++person)
    for (const auto& f : samples_of(person, 2)) out.push_back(f);
  return out;
}

std::vector<cv::Mat> strangers() {
  std::vector<cv::Mat> out;
  for (int person = 900; person < 960; ++person) out.push_back(noisy_copy(face_pattern(person), 77));
  return out;
}

std::shared_ptr<const rec::Recognizer> gallery_of(int people) {
  std::vector<rec::LabelledFace> faces;
  for (int p = 1; p <= people; ++p)
    for (const auto& f : samples_of(p)) faces.push_back(f);
  return rec::Recognizer::train(rec::RecognizerParams{}, faces, background());
}

double accepted_rate(const rec::Recognizer& model, int person) {
  int right = 0, probes = 20;
  for (int s = 0; s < probes; ++s) right += model.predict(noisy_copy(face_pattern(person), 300 + s)).label == person ? 1 : 0;
  return static_cast<double>(right) / probes;
}

TEST(BackgroundRecognition, OnePersonGalleryNamesItsPersonAndRejectsEveryoneElse) {
  const auto model = gallery_of(1);
  EXPECT_GE(accepted_rate(*model, 1), 0.95);
  int refused = 0;
  for (const auto& s : strangers()) refused += model->predict(s).label ? 0 : 1;
  EXPECT_GE(refused, static_cast<int>(std::ceil(0.98 * static_cast<double>(strangers().size()))));
}

TEST(BackgroundRecognition, AddingPeopleNeverMakesAStrangerEasierToAccept) {
  const auto probes = strangers();
  std::vector<bool> refused_before;
  for (const auto& s : probes) refused_before.push_back(!gallery_of(1)->predict(s).label);
  for (const int people : {2, 5}) {
    const auto model = gallery_of(people);
    for (int p = 1; p <= people; ++p) EXPECT_GE(accepted_rate(*model, p), 0.95) << people << " enrolled, person " << p;
    for (std::size_t i = 0; i < probes.size(); ++i)
      if (refused_before[i]) {
        EXPECT_FALSE(model->predict(probes[i]).label) << people << " enrolled, stranger " << i;
      }
  }
}

TEST(BackgroundRecognition, ExplainsTheDecision) {
  const auto model = gallery_of(2);
  const auto m = model->predict(noisy_copy(face_pattern(1), 301));
  ASSERT_EQ(m.label, 1);
  EXPECT_LE(m.distance, m.threshold);
  ASSERT_TRUE(m.next_distance);
  EXPECT_GT(*m.next_distance, m.distance);
  ASSERT_TRUE(m.background_distance);
  EXPECT_FALSE(m.nearer_background());
  const auto s = model->predict(strangers().front());
  EXPECT_FALSE(s.label);
  EXPECT_TRUE(s.nearer_background() || s.distance > s.threshold);
}

TEST(BackgroundRecognition, SerialisedModelKeepsItsBackground) {
  const auto model = gallery_of(1);
  const auto copy = rec::Recognizer::deserialize(model->serialize());
  EXPECT_EQ(copy->background(), model->background());
  EXPECT_FALSE(copy->background().empty());
  for (const auto& s : strangers()) EXPECT_EQ(copy->predict(s).label, model->predict(s).label);
  EXPECT_EQ(copy->predict(noisy_copy(face_pattern(1), 301)).label, 1);
}

TEST(BackgroundRecognition, NeedsSomeoneEnrolled) {
  EXPECT_THROW((void)rec::Recognizer::train(rec::RecognizerParams{}, {}, background()), std::invalid_argument);
}

TEST(ImpostorCap, AcceptsAtMostTheAllowedShare) {
  std::vector<double> impostor;
  for (int i = 1; i <= 100; ++i) impostor.push_back(i);
  const double t = rec::impostor_cap(impostor, 0.02);
  EXPECT_GE(t, 2.0);
  EXPECT_LT(t, 3.0);
  EXPECT_LT(rec::impostor_cap(impostor, 0.0), 1.0);
}

TEST(ImpostorCap, RefusedImpostorsNeverBind) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(std::isinf(rec::impostor_cap({inf, inf, inf}, 0.01)));
  EXPECT_TRUE(std::isinf(rec::impostor_cap({}, 0.01)));
  EXPECT_LT(rec::impostor_cap({5.0, inf, inf}, 0.01), 5.0);
}

TEST(Retrainer, OnePersonWithABackgroundIsRecognised) {
  auto holder = std::make_shared<rec::ModelHolder>();
  std::optional<rec::TrainingOutcome> seen;
  rec::Retrainer trainer(holder, rec::RecognizerParams{}, [&](const rec::TrainingOutcome& o) { seen = o; });
  rec::TrainingJob job;
  job.faces = samples_of(7);
  job.people[7] = rec::Person{7, "master", minder::core::Role::master};
  job.background = background();
  trainer.submit(job);
  trainer.wait_idle();
  ASSERT_TRUE(seen);
  EXPECT_FALSE(seen->error) << seen->error.value_or("");
  ASSERT_TRUE(holder->load()->recognizer);
  EXPECT_EQ(holder->load()->recognizer->predict(noisy_copy(face_pattern(7), 301)).label, 7);
}

// A NumPy file as numpy.save writes it: version 1.0, a padded dict header, C-order data.
void write_npy(const std::filesystem::path& path, const std::string& descr, int n, int h, int w, const void* data,
               std::size_t bytes) {
  std::string header = "{'descr': '" + descr + "', 'fortran_order': False, 'shape': (" + std::to_string(n) + ", " +
                       std::to_string(h) + ", " + std::to_string(w) + "), }";
  while ((10 + header.size() + 1) % 64 != 0) header += ' ';
  header += '\n';
  std::ofstream out(path, std::ios::binary);
  out.write("\x93NUMPY\x01\x00", 8);
  const auto len = static_cast<std::uint16_t>(header.size());
  out.put(static_cast<char>(len & 0xff)).put(static_cast<char>(len >> 8));
  out.write(header.data(), static_cast<std::streamsize>(header.size()));
  out.write(static_cast<const char*>(data), static_cast<std::streamsize>(bytes));
}

TEST(FaceCohort, ReadsTheFirstImagesOfANpyArray) {
  const auto path = std::filesystem::temp_directory_path() / "minder_cohort_test.npy";
  std::vector<double> pixels(3 * 6 * 5);
  for (std::size_t i = 0; i < pixels.size(); ++i) pixels[i] = static_cast<double>(i % 30) / 29.0;
  write_npy(path, "<f8", 3, 6, 5, pixels.data(), pixels.size() * sizeof(double));
  const auto faces = rec::read_face_cohort(path, 2);
  ASSERT_EQ(faces.size(), 2u);
  EXPECT_EQ(faces[0].size(), cv::Size(5, 6));
  EXPECT_EQ(faces[0].type(), CV_8UC1);
  EXPECT_EQ(faces[1].at<std::uint8_t>(5, 4), 255);
  EXPECT_EQ(faces[1].at<std::uint8_t>(0, 0), 0);
  std::filesystem::remove(path);
}

TEST(FaceCohort, RefusesWhatItCannotRead) {
  const auto dir = std::filesystem::temp_directory_path();
  EXPECT_THROW((void)rec::read_face_cohort(dir / "minder_no_such_cohort.npy"), std::runtime_error);
  const auto bad = dir / "minder_cohort_bad.npy";
  std::ofstream(bad) << "not numpy";
  EXPECT_THROW((void)rec::read_face_cohort(bad), std::runtime_error);
  std::vector<std::uint8_t> short_data(10);
  write_npy(bad, "|u1", 2, 8, 8, short_data.data(), short_data.size());
  EXPECT_THROW((void)rec::read_face_cohort(bad), std::runtime_error);
  std::filesystem::remove(bad);
}

}  // namespace
