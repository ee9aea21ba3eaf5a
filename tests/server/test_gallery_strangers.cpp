// The stranger tables of the gallery on a real SQLite file: sightings grouped and kept across
// reopening, the limits, retention purges, enrolment moving the thumbnails into samples, and a
// gallery written with the schema that predates the stranger tables.
#include <minder/server/gallery/gallery.hpp>

#include "support/gallery_errors.hpp"

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <filesystem>
#include <unistd.h>

namespace {

namespace g = minder::server::gallery;
namespace rec = minder::core::recognize;
using minder::core::Role;
using Kind = g::GalleryError::Kind;
using Time = std::chrono::system_clock::time_point;
using std::chrono::hours;

class GalleryStrangers : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("minder_strangers_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path db() const { return dir_ / "gallery.sqlite"; }
  std::filesystem::path dir_;
};

const Time kDay0 = Time(std::chrono::seconds(1'800'000'000));

g::NewSample thumb(int shade) {
  return {"\x89PNG-thumb-" + std::to_string(shade), "image/png", cv::Mat(56, 46, CV_8U, cv::Scalar(shade)), "stranger-track:1"};
}

g::StrangerSighting sighting(std::vector<float> centroid, Time seen, std::vector<g::NewSample> thumbs, int members = 1) {
  return {{std::move(centroid), members}, seen, std::move(thumbs)};
}

constexpr auto kind_of = minder::test::gallery_error_of;

TEST_F(GalleryStrangers, SightingsGroupAndSurviveReopening) {
  std::int64_t id = 0;
  {
    g::Gallery gallery(db());
    const auto made = gallery.create_stranger(sighting({1, 0}, kDay0, {thumb(1), thumb(2)}), 10, 3);
    id = made.stranger.id;
    EXPECT_TRUE(made.evicted.empty());
    EXPECT_EQ(made.stranger.times_seen, 1);
    EXPECT_EQ(made.stranger.first_seen, made.stranger.last_seen);
    EXPECT_EQ(made.stranger.thumbnails.size(), 2u);
    const auto again = gallery.add_sighting(id, sighting({0.6f, 0.8f}, kDay0 + hours(5), {thumb(3), thumb(4)}, 2), 3);
    EXPECT_EQ(again.times_seen, 2);
    EXPECT_EQ(again.first_seen, made.stranger.first_seen);
    EXPECT_GT(again.last_seen, made.stranger.last_seen);
    ASSERT_EQ(again.thumbnails.size(), 3u);  // the newest three
    EXPECT_EQ(gallery.stranger_thumbnail(id, again.thumbnails.back()).bytes, thumb(4).image);
    EXPECT_EQ(kind_of([&] { (void)gallery.stranger_thumbnail(id, made.stranger.thumbnails.front()); }), Kind::not_found);
  }
  g::Gallery gallery(db());
  const auto groups = gallery.stranger_groups();
  ASSERT_EQ(groups.size(), 1u);
  EXPECT_EQ(groups.at(id).members, 2);
  EXPECT_EQ(groups.at(id).centroid, (rec::Descriptor{0.6f, 0.8f}));
  const auto listed = gallery.list_strangers();
  ASSERT_EQ(listed.size(), 1u);
  EXPECT_EQ(listed[0].times_seen, 2);
  EXPECT_EQ(listed[0].last_seen, "2027-01-15T13:00:00.000Z");
  EXPECT_EQ(gallery.stranger_thumbnail(id, listed[0].thumbnails.front()).content_type, "image/png");
}

TEST_F(GalleryStrangers, StrangerFacesAreTheMostRecentlySeensCropsByStranger) {
  g::Gallery gallery(db());
  const auto old = gallery.create_stranger(sighting({1, 0}, kDay0, {thumb(10), thumb(11)}), 10, 6).stranger.id;
  const auto recent = gallery.create_stranger(sighting({0, 1}, kDay0 + hours(1), {thumb(20)}), 10, 6).stranger.id;
  const auto faces = gallery.stranger_faces(1);
  ASSERT_EQ(faces.size(), 1u);
  EXPECT_EQ(faces[0].label, recent);
  EXPECT_EQ(faces[0].face.at<uchar>(0, 0), 20);
  const auto both = gallery.stranger_faces(10);
  ASSERT_EQ(both.size(), 3u);
  EXPECT_EQ(both[1].label, old);
  EXPECT_EQ(both[2].face.at<uchar>(0, 0), 11);
  EXPECT_TRUE(gallery.stranger_faces(0).empty());
}

TEST_F(GalleryStrangers, ANewStrangerBeyondTheLimitDeletesTheLeastRecentlySeen) {
  g::Gallery gallery(db());
  const auto a = gallery.create_stranger(sighting({1, 0}, kDay0, {thumb(1)}), 2, 3).stranger.id;
  const auto b = gallery.create_stranger(sighting({0, 1}, kDay0 + hours(1), {thumb(2)}), 2, 3).stranger.id;
  gallery.add_sighting(a, sighting({1, 0}, kDay0 + hours(2), {thumb(3)}, 2), 3);  // a is now the more recent
  const auto c = gallery.create_stranger(sighting({-1, 0}, kDay0 + hours(3), {thumb(4)}), 2, 3);
  EXPECT_EQ(c.evicted, (std::vector<std::int64_t>{b}));
  const auto left = gallery.list_strangers();
  ASSERT_EQ(left.size(), 2u);
  EXPECT_EQ(left[0].id, c.stranger.id);  // most recently seen first
  EXPECT_EQ(left[1].id, a);
  EXPECT_GT(c.stranger.id, b);  // numbers are never reused
}

TEST_F(GalleryStrangers, PurgeDeletesThoseNotSeenSinceTheCutoffOrEveryone) {
  g::Gallery gallery(db());
  const auto old_one = gallery.create_stranger(sighting({1, 0}, kDay0, {thumb(1)}), 10, 3).stranger.id;
  const auto recent = gallery.create_stranger(sighting({0, 1}, kDay0 + hours(48), {thumb(2)}), 10, 3).stranger.id;
  EXPECT_EQ(gallery.purge_strangers(kDay0 + hours(24)), (std::vector<std::int64_t>{old_one}));
  EXPECT_EQ(kind_of([&] { (void)gallery.get_stranger(old_one); }), Kind::not_found);
  EXPECT_EQ(gallery.get_stranger(recent).times_seen, 1);
  EXPECT_EQ(gallery.purge_strangers(std::nullopt), (std::vector<std::int64_t>{recent}));
  EXPECT_TRUE(gallery.list_strangers().empty());
  EXPECT_TRUE(gallery.stranger_groups().empty());
}

TEST_F(GalleryStrangers, EnrolMovesTheThumbnailsIntoSamplesOfANewPerson) {
  g::Gallery gallery(db());
  gallery.create_person("Ada", Role::master);
  const auto id = gallery.create_stranger(sighting({1, 0}, kDay0, {thumb(10), thumb(20), thumb(30)}), 10, 6).stranger.id;
  // A name in use or a second master: nothing changes.
  EXPECT_EQ(kind_of([&] { gallery.enrol_stranger(id, "Ada", Role::known); }), Kind::conflict);
  EXPECT_EQ(kind_of([&] { gallery.enrol_stranger(id, "Bo", Role::master); }), Kind::conflict);
  EXPECT_EQ(kind_of([&] { gallery.enrol_stranger(id, "", Role::known); }), Kind::invalid);
  EXPECT_EQ(gallery.get_stranger(id).thumbnails.size(), 3u);
  EXPECT_EQ(kind_of([&] { gallery.enrol_stranger(id + 100, "Bo", Role::known); }), Kind::not_found);

  const auto bo = gallery.enrol_stranger(id, "Bo", Role::known);
  EXPECT_EQ(bo.name, "Bo");
  EXPECT_EQ(bo.samples, 3);
  const auto samples = gallery.list_samples(bo.id);
  ASSERT_EQ(samples.size(), 3u);
  EXPECT_EQ(samples[0].source, "stranger:" + std::to_string(id));
  EXPECT_EQ(gallery.sample_image(bo.id, samples[0].id).bytes, thumb(10).image);
  EXPECT_EQ(kind_of([&] { (void)gallery.get_stranger(id); }), Kind::not_found);
  const auto job = gallery.training_job();
  EXPECT_EQ(job.people.count(bo.id), 1u);
  EXPECT_EQ(std::count_if(job.faces.begin(), job.faces.end(), [&](const auto& f) { return f.label == bo.id; }), 3);
}

TEST_F(GalleryStrangers, EnrolIntoAnExistingPersonAddsTheThumbnailsToTheirSamples) {
  g::Gallery gallery(db());
  const auto ada = gallery.create_person("Ada", Role::known);
  gallery.add_sample(ada.id, thumb(1));
  const auto id = gallery.create_stranger(sighting({1, 0}, kDay0, {thumb(2), thumb(3)}), 10, 6).stranger.id;
  EXPECT_EQ(kind_of([&] { gallery.enrol_stranger_as(id, ada.id + 100); }), Kind::not_found);
  EXPECT_EQ(gallery.get_stranger(id).thumbnails.size(), 2u);
  EXPECT_EQ(gallery.enrol_stranger_as(id, ada.id).samples, 3);
  EXPECT_EQ(gallery.list_people().size(), 1u);
  EXPECT_TRUE(gallery.list_strangers().empty());
}

TEST_F(GalleryStrangers, BadSightingsAndUnknownIdsAreClearErrors) {
  g::Gallery gallery(db());
  EXPECT_EQ(kind_of([&] { gallery.create_stranger(sighting({}, kDay0, {thumb(1)}), 10, 3); }), Kind::invalid);
  EXPECT_EQ(kind_of([&] { gallery.create_stranger(sighting({1}, kDay0, {thumb(1)}), 0, 3); }), Kind::invalid);
  g::NewSample colour = thumb(1);
  colour.crop = cv::Mat(4, 4, CV_8UC3);
  EXPECT_EQ(kind_of([&] { gallery.create_stranger(sighting({1}, kDay0, {colour}), 10, 3); }), Kind::invalid);
  EXPECT_EQ(kind_of([&] { gallery.add_sighting(7, sighting({1}, kDay0, {thumb(1)}), 3); }), Kind::not_found);
  EXPECT_EQ(kind_of([&] { gallery.delete_stranger(7); }), Kind::not_found);
  EXPECT_TRUE(gallery.list_strangers().empty());
}

// The schema of every gallery written before the stranger tables existed (user_version 0).
constexpr const char* kVersion0Schema = R"sql(
CREATE TABLE people (
  id      INTEGER PRIMARY KEY,
  name    TEXT NOT NULL UNIQUE CHECK (length(name) > 0),
  role    TEXT NOT NULL CHECK (role IN ('master', 'known')),
  created TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')));
CREATE UNIQUE INDEX one_master ON people(role) WHERE role = 'master';
CREATE TABLE samples (
  id           INTEGER PRIMARY KEY,
  person_id    INTEGER NOT NULL REFERENCES people(id) ON DELETE CASCADE,
  image        BLOB NOT NULL,
  content_type TEXT NOT NULL,
  crop         BLOB NOT NULL,
  source       TEXT NOT NULL,
  created      TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')));
CREATE INDEX samples_person ON samples(person_id);
CREATE TABLE model (
  id      INTEGER PRIMARY KEY CHECK (id = 1),
  blob    BLOB NOT NULL,
  created TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')));
INSERT INTO people(id, name, role) VALUES (1, 'Ada', 'master'), (2, 'Bob', 'known');
INSERT INTO samples(person_id, image, content_type, crop, source) VALUES (1, x'FFD8FF', 'image/jpeg', x'00', 'upload');
INSERT INTO model(id, blob) VALUES (1, 'model-bytes');
)sql";

void raw_exec(const std::filesystem::path& path, const std::string& sql) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  char* err = nullptr;
  const int rc = sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &err);
  EXPECT_EQ(rc, SQLITE_OK) << (err ? err : "");
  sqlite3_free(err);
  sqlite3_close(db);
}

int user_version(const std::filesystem::path& path) {
  sqlite3* db = nullptr;
  sqlite3_open(path.c_str(), &db);
  sqlite3_stmt* s = nullptr;
  sqlite3_prepare_v2(db, "PRAGMA user_version", -1, &s, nullptr);
  const int v = sqlite3_step(s) == SQLITE_ROW ? sqlite3_column_int(s, 0) : -1;
  sqlite3_finalize(s);
  sqlite3_close(db);
  return v;
}

TEST_F(GalleryStrangers, AGalleryWithoutStrangerTablesOpensWithEverythingKept) {
  raw_exec(db(), kVersion0Schema);
  ASSERT_EQ(user_version(db()), 0);
  {
    g::Gallery gallery(db());
    const auto people = gallery.list_people();
    ASSERT_EQ(people.size(), 2u);
    EXPECT_EQ(people[0].name, "Ada");
    EXPECT_EQ(people[0].role, Role::master);
    EXPECT_EQ(people[0].samples, 1);
    EXPECT_EQ(gallery.load_model(), "model-bytes");
    EXPECT_TRUE(gallery.list_strangers().empty());
    const auto id = gallery.create_stranger(sighting({1, 0}, kDay0, {thumb(1)}), 10, 3).stranger.id;
    EXPECT_EQ(gallery.enrol_stranger(id, "Cy", Role::known).samples, 1);
  }
  EXPECT_GE(user_version(db()), 1);
  g::Gallery reopened(db());  // migrating is done once; opening again changes nothing
  EXPECT_EQ(reopened.list_people().size(), 3u);
}

TEST_F(GalleryStrangers, AGalleryFromANewerProgramIsRefusedAndKeepsItsVersion) {
  raw_exec(db(), std::string(kVersion0Schema) + "PRAGMA user_version = 999;");
  EXPECT_EQ(kind_of([&] { g::Gallery gallery(db()); }), Kind::storage);
  EXPECT_EQ(user_version(db()), 999);
}

}  // namespace
