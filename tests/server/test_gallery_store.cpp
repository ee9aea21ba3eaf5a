#include <minder/server/gallery/gallery.hpp>

#include "support/gallery_errors.hpp"

#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <sys/wait.h>
#include <unistd.h>

namespace {

namespace g = minder::server::gallery;
using minder::core::Role;
using Kind = g::GalleryError::Kind;

class GalleryTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("minder_gallery_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path db() const { return dir_ / "data" / "gallery.sqlite"; }
  std::filesystem::path dir_;
};

g::NewSample sample(int shade) {
  return {"\x89PNG-bytes-" + std::to_string(shade), "image/png", cv::Mat(56, 46, CV_8U, cv::Scalar(shade)), "upload"};
}

constexpr auto kind_of = minder::test::gallery_error_of;

TEST_F(GalleryTest, PersistsPeopleSamplesAndModelAcrossReopen) {
  std::int64_t ann = 0, sid = 0;
  {
    g::Gallery gallery(db());
    ann = gallery.create_person("Ann", Role::master).id;
    gallery.create_person("Bob", Role::known);
    sid = gallery.add_samples(ann, {sample(10), sample(20)}).front().id;
    gallery.store_model("model-bytes");
  }
  g::Gallery gallery(db());
  const auto people = gallery.list_people();
  ASSERT_EQ(people.size(), 2u);
  EXPECT_EQ(people[0].name, "Ann");
  EXPECT_EQ(people[0].role, Role::master);
  EXPECT_EQ(people[0].samples, 2);
  EXPECT_FALSE(people[0].created.empty());
  EXPECT_EQ(gallery.master()->id, ann);
  const auto image = gallery.sample_image(ann, sid);
  EXPECT_EQ(image.bytes, "\x89PNG-bytes-10");
  EXPECT_EQ(image.content_type, "image/png");
  EXPECT_EQ(gallery.load_model(), "model-bytes");
  const auto job = gallery.training_job();
  ASSERT_EQ(job.faces.size(), 2u);
  EXPECT_EQ(job.faces[0].label, ann);
  EXPECT_EQ(job.faces[0].face.size(), cv::Size(46, 56));
  EXPECT_EQ(job.faces[0].face.at<unsigned char>(0, 0), 10);  // the crop is stored losslessly
  EXPECT_EQ(job.people.size(), 2u);
}

TEST_F(GalleryTest, AtMostOneMasterAndSetMasterMovesTheRole) {
  g::Gallery gallery(db());
  const auto ann = gallery.create_person("Ann", Role::master);
  const auto bob = gallery.create_person("Bob", Role::known);
  EXPECT_EQ(kind_of([&] { gallery.create_person("Cy", Role::master); }), Kind::conflict);
  EXPECT_EQ(kind_of([&] { gallery.patch_person(bob.id, std::nullopt, Role::master); }), Kind::conflict);
  gallery.set_master(bob.id);
  EXPECT_EQ(gallery.master()->id, bob.id);
  EXPECT_EQ(gallery.get_person(ann.id).role, Role::known);
  gallery.set_master(std::nullopt);
  EXPECT_FALSE(gallery.master());
}

TEST_F(GalleryTest, ClearErrorsForUnknownIdsDuplicatesAndBadInput) {
  g::Gallery gallery(db());
  const auto ann = gallery.create_person("Ann", Role::known);
  EXPECT_EQ(kind_of([&] { gallery.create_person("Ann", Role::known); }), Kind::conflict);
  EXPECT_EQ(kind_of([&] { gallery.create_person("", Role::known); }), Kind::invalid);
  EXPECT_EQ(kind_of([&] { gallery.create_person("X", Role::stranger); }), Kind::invalid);
  EXPECT_EQ(kind_of([&] { (void)gallery.get_person(999); }), Kind::not_found);
  EXPECT_EQ(kind_of([&] { gallery.delete_person(999); }), Kind::not_found);
  EXPECT_EQ(kind_of([&] { gallery.add_sample(999, sample(1)); }), Kind::not_found);
  EXPECT_EQ(kind_of([&] { gallery.delete_sample(ann.id, 999); }), Kind::not_found);
  EXPECT_EQ(kind_of([&] { (void)gallery.sample_image(ann.id, 999); }), Kind::not_found);
  EXPECT_EQ(kind_of([&] { gallery.set_master(999); }), Kind::not_found);
  EXPECT_EQ(kind_of([&] { gallery.add_sample(ann.id, {"", "image/png", cv::Mat(4, 4, CV_8U), "upload"}); }),
            Kind::invalid);
  EXPECT_TRUE(gallery.list_samples(ann.id).empty());
}

TEST_F(GalleryTest, AFailedTransactionStoresNothing) {
  g::Gallery gallery(db());
  gallery.create_person("Ann", Role::master);
  const auto bob = gallery.create_person("Bob", Role::known);
  // The rename is applied first inside the transaction, then the role change conflicts.
  EXPECT_EQ(kind_of([&] { gallery.patch_person(bob.id, std::string("Robert"), Role::master); }), Kind::conflict);
  EXPECT_EQ(gallery.get_person(bob.id).name, "Bob");
  // A batch with one bad sample stores none of them.
  EXPECT_EQ(kind_of([&] { gallery.add_samples(bob.id, {sample(1), g::NewSample{"x", "image/png", cv::Mat(), "upload"}}); }),
            Kind::invalid);
  EXPECT_TRUE(gallery.list_samples(bob.id).empty());
}

TEST_F(GalleryTest, DeletingAPersonDeletesTheirSamples) {
  g::Gallery gallery(db());
  const auto ann = gallery.create_person("Ann", Role::known);
  const auto bob = gallery.create_person("Bob", Role::known);
  gallery.add_samples(ann.id, {sample(1), sample(2)});
  const auto b = gallery.add_sample(bob.id, sample(3));
  gallery.delete_person(ann.id);
  EXPECT_EQ(gallery.training_job().faces.size(), 1u);
  gallery.delete_sample(bob.id, b.id);
  EXPECT_TRUE(gallery.list_samples(bob.id).empty());
  EXPECT_EQ(gallery.get_person(bob.id).samples, 0);
}

TEST_F(GalleryTest, AcknowledgedEnrolmentSurvivesKill9) {
  {
    g::Gallery create(db());  // schema exists before the child starts
  }
  int ack[2];
  ASSERT_EQ(::pipe(ack), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ::close(ack[0]);
    g::Gallery gallery(db());
    const auto p = gallery.create_person("Ann", Role::master);
    gallery.add_samples(p.id, {sample(7), sample(8), sample(9)});
    const char ok = 'k';
    (void)!::write(ack[1], &ok, 1);  // acknowledged: the call returned
    for (;;) ::pause();               // killed here, the connection never closed
  }
  ::close(ack[1]);
  char got = 0;
  ASSERT_EQ(::read(ack[0], &got, 1), 1);
  ::close(ack[0]);
  ::kill(child, SIGKILL);
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));

  g::Gallery gallery(db());
  const auto people = gallery.list_people();
  ASSERT_EQ(people.size(), 1u);
  EXPECT_EQ(people[0].name, "Ann");
  EXPECT_EQ(people[0].samples, 3);
}

}  // namespace
