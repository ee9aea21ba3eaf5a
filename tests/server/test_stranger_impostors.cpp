// The strangers the StrangerBook keeps are the enrolment's impostors: once the robot has seen
// (and kept) a stranger, the retrained model holds that face as a background person and refuses
// it more firmly; forgetting the stranger, or switching the book off, takes it out again.
#include <minder/server/strangers/stranger_book.hpp>

#include "support/face_patterns.hpp"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <filesystem>
#include <unistd.h>

namespace {

using namespace minder;
namespace rec = core::recognize;
using server::StrangerBook;
using server::StrangerParams;
using test::face_pattern;
using test::noisy_copy;

constexpr int kMasterFace = 3;
constexpr int kStrangerFace = 777;
constexpr std::size_t kCohortPeople = 30;

server::gallery::NewSample sample_of(const cv::Mat& crop) {
  server::gallery::NewSample n;
  n.crop = crop;
  std::vector<uchar> png;
  cv::imencode(".png", crop, png);
  n.image.assign(png.begin(), png.end());
  n.content_type = "image/png";
  n.source = "test";
  return n;
}

class StrangerImpostors : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("minder_impostors_" + std::to_string(::getpid()) + "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    server::EnrolmentParams ep;
    ep.detector.method = core::DetectorMethod::haar;
    for (int person = 0; person < static_cast<int>(kCohortPeople); ++person)
      for (int s = 0; s < 2; ++s) ep.background.push_back({noisy_copy(face_pattern(600 + person), s), person});
    enrolment_ = std::make_unique<server::Enrolment>(dir_ / "gallery.sqlite", holder_, ep);
    master_ = enrolment_->gallery().create_person("master", core::Role::master).id;
    std::vector<server::gallery::NewSample> samples;
    for (int s = 0; s < 8; ++s) samples.push_back(sample_of(noisy_copy(face_pattern(kMasterFace), s)));
    enrolment_->gallery().add_samples(master_, samples);
    enrolment_->retrain();  // the model of the gallery alone; the book retrains from here on
  }
  void TearDown() override {
    book_.reset();
    enrolment_.reset();
    std::filesystem::remove_all(dir_);
  }
  static StrangerParams enabled(bool on = true) {
    StrangerParams p;
    p.enabled = on;
    return p;
  }
  // The model once the book and the retrainings it asked for have settled.
  std::shared_ptr<const rec::Recognizer> settled() {
    if (book_) book_->wait_idle();
    enrolment_->wait_idle();
    const auto model = holder_->load();
    return model ? model->recognizer : nullptr;
  }
  // The robot sees the stranger once (one sighting of several crops).
  void stranger_seen() {
    std::vector<server::gallery::NewSample> crops;
    for (int s = 0; s < 4; ++s) crops.push_back(sample_of(noisy_copy(face_pattern(kStrangerFace), s)));
    ASSERT_TRUE(book_->submit(std::move(crops)));
  }
  // How far the nearest background face lies, relative to the nearest enrolled person: below 1
  // the stranger is refused at any threshold, and the lower, the firmer.
  static double background_ratio(const rec::Recognizer& r) {
    const auto m = r.predict(noisy_copy(face_pattern(kStrangerFace), 90));
    EXPECT_FALSE(m.label) << "the stranger was named";
    return m.background_distance ? *m.background_distance / m.distance : 1e9;
  }
  static bool names_master(const rec::Recognizer& r, std::int64_t id) {
    const auto m = r.predict(noisy_copy(face_pattern(kMasterFace), 50));
    return m.label && *m.label == static_cast<int>(id);
  }

  std::filesystem::path dir_;
  std::shared_ptr<rec::ModelHolder> holder_ = std::make_shared<rec::ModelHolder>();
  std::unique_ptr<server::Enrolment> enrolment_;
  std::unique_ptr<StrangerBook> book_;
  std::int64_t master_ = 0;
};

TEST_F(StrangerImpostors, AStrangerKeptByTheBookIsRefusedMoreFirmly) {
  book_ = std::make_unique<StrangerBook>(*enrolment_, enabled());
  const auto before = settled();
  ASSERT_TRUE(before);
  ASSERT_EQ(before->background().size(), kCohortPeople);
  const double ratio_before = background_ratio(*before);

  stranger_seen();
  const auto after = settled();
  ASSERT_TRUE(after);
  ASSERT_EQ(enrolment_->gallery().list_strangers().size(), 1u);
  EXPECT_EQ(after->background().size(), kCohortPeople + 1);
  const double ratio_after = background_ratio(*after);
  EXPECT_LT(ratio_after, 1.0) << "a background face should be nearer than the master";
  EXPECT_LT(ratio_after, ratio_before);
  EXPECT_TRUE(names_master(*after, master_));
}

TEST_F(StrangerImpostors, ForgettingAStrangerTakesItOutOfTheModel) {
  book_ = std::make_unique<StrangerBook>(*enrolment_, enabled());
  stranger_seen();
  ASSERT_EQ(settled()->background().size(), kCohortPeople + 1);
  const auto id = enrolment_->gallery().list_strangers().at(0).id;
  enrolment_->gallery().delete_stranger(id);
  book_->forget({id});
  EXPECT_EQ(settled()->background().size(), kCohortPeople);
}

TEST_F(StrangerImpostors, OnlyAnOptedInBookLendsItsStrangers) {
  book_ = std::make_unique<StrangerBook>(*enrolment_, enabled());
  stranger_seen();
  ASSERT_EQ(settled()->background().size(), kCohortPeople + 1);
  book_->set_params(enabled(false));
  EXPECT_EQ(settled()->background().size(), kCohortPeople);
  // A book that starts switched off over a gallery that keeps strangers lends none.
  book_.reset();
  book_ = std::make_unique<StrangerBook>(*enrolment_, enabled(false));
  EXPECT_EQ(settled()->background().size(), kCohortPeople);
  book_->set_params(enabled());
  EXPECT_EQ(settled()->background().size(), kCohortPeople + 1);
}

}  // namespace
