// The stranger routes on a real server: strangers written into the gallery before start-up
// (list, read, thumbnails, enrol, delete, purge, bad input, retention at start), and strangers
// the running server groups itself from the synthetic source's drawn faces.
#include "support/app_fixture.hpp"
#include "support/http_client.hpp"

#include <minder/server/gallery/gallery.hpp>
#include <minder/server/strangers/stranger_params.hpp>

#include <gtest/gtest.h>

#include <thread>

namespace {

using minder::test::HttpClient;
using minder::test::HttpResult;
using minder::test::RunningApp;
using nlohmann::json;
namespace http = boost::beast::http;
namespace g = minder::server::gallery;

class ApiStrangers : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("minder-strangers-" + std::to_string(::getpid()) + "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // A stranger last seen `days_ago`, with `thumbs` thumbnails; its id.
  std::int64_t seed_stranger(double days_ago, int thumbs, float direction) {
    g::Gallery gallery(dir_ / "gallery.sqlite");
    std::vector<g::NewSample> samples;
    for (int i = 0; i < thumbs; ++i)
      samples.push_back({"\x89PNG-thumb-" + std::to_string(i), "image/png", cv::Mat(56, 46, CV_8U, cv::Scalar(10 * i)), "test"});
    const auto seen = std::chrono::system_clock::now() - minder::server::days_duration(days_ago);
    g::StrangerSighting sighting;
    sighting.group.centroid = {direction, 1 - direction};
    sighting.group.members = 1;
    sighting.seen = seen;
    sighting.thumbnails = std::move(samples);
    return gallery.create_stranger(sighting, 100, 6).stranger.id;
  }
  std::filesystem::path dir_;
};

HttpResult post(HttpClient& c, const std::string& target, const std::string& body) {
  return c.request(http::verb::post, target, body);
}

TEST_F(ApiStrangers, ListReadEnrolDeleteAndRefuseBadInput) {
  const auto ann = seed_stranger(1, 3, 1.f), bea = seed_stranger(0.5, 2, 0.f), cy = seed_stranger(2, 1, 0.5f);
  RunningApp app(json::object(), dir_);
  HttpClient c(app.port());
  const std::string a = "/api/v1/strangers/" + std::to_string(ann), b = "/api/v1/strangers/" + std::to_string(bea),
                    c3 = "/api/v1/strangers/" + std::to_string(cy);

  const auto list = c.get("/api/v1/strangers").json();
  EXPECT_EQ(list["enabled"], false);
  ASSERT_EQ(list["strangers"].size(), 3u);
  EXPECT_EQ(list["strangers"][0]["id"], bea);  // the more recently seen first
  EXPECT_EQ(list["strangers"][1]["label"], "stranger " + std::to_string(ann));
  const auto one = c.get(a).json();
  EXPECT_EQ(one["times_seen"], 1);
  ASSERT_EQ(one["thumbnails"].size(), 3u);
  const auto image = c.get(one["thumbnails"][0]["href"].get<std::string>());
  EXPECT_EQ(image.status, 200u);
  EXPECT_EQ(image.body, "\x89PNG-thumb-0");
  EXPECT_EQ(image.headers.at("Content-Type"), "image/png");
  EXPECT_EQ(c.get(a + "/thumbnails/999999").status, 404u);
  EXPECT_EQ(c.get("/api/v1/strangers/999999").status, 404u);
  EXPECT_EQ(c.get("/api/v1/strangers/seven").status, 404u);

  // Malformed JSON, wrong types, unknown fields: 400 and nothing changes.
  EXPECT_EQ(post(c, a + "/enrol", "{\"name\":").status, 400u);
  EXPECT_EQ(post(c, a + "/enrol", json{{"name", 5}}.dump()).status, 400u);
  EXPECT_EQ(post(c, a + "/enrol", json::object().dump()).status, 400u);
  EXPECT_EQ(post(c, a + "/enrol", json{{"name", "Ann"}, {"role", "boss"}}.dump()).status, 400u);
  EXPECT_EQ(post(c, a + "/enrol", json{{"name", "Ann"}, {"age", 3}}.dump()).status, 400u);
  EXPECT_EQ(post(c, "/api/v1/strangers/999999/enrol", json{{"name", "Ann"}}.dump()).status, 404u);
  EXPECT_EQ(c.request(http::verb::post, a + "/enrol", "name=Ann", "text/plain").status, 415u);
  EXPECT_EQ(c.get(a).json()["thumbnails"].size(), 3u);

  const auto enrolled = post(c, a + "/enrol", json{{"name", "Ann"}, {"role", "master"}}.dump());
  ASSERT_EQ(enrolled.status, 201u) << enrolled.body;
  EXPECT_EQ(enrolled.json()["name"], "Ann");
  EXPECT_EQ(enrolled.json()["role"], "master");
  EXPECT_EQ(enrolled.json()["samples"], 3);
  const auto person = "/api/v1/people/" + std::to_string(enrolled.json()["id"].get<int>());
  EXPECT_EQ(c.get(person + "/samples").json()["samples"].size(), 3u);
  EXPECT_EQ(c.get(a).status, 404u);
  // A name in use, or a second master: 409, the stranger stays.
  EXPECT_EQ(post(c, b + "/enrol", json{{"name", "Ann"}}.dump()).status, 409u);
  EXPECT_EQ(post(c, b + "/enrol", json{{"name", "Bea"}, {"role", "master"}}.dump()).status, 409u);
  EXPECT_EQ(c.get(b).status, 200u);

  // Into the existing person instead: 200, the person has the samples of both.
  EXPECT_EQ(post(c, b + "/enrol", json{{"person_id", "Ann"}}.dump()).status, 400u);
  EXPECT_EQ(post(c, b + "/enrol", json{{"person_id", 1}, {"name", "Ann"}}.dump()).status, 400u);
  EXPECT_EQ(post(c, b + "/enrol", json{{"person_id", 999999}}.dump()).status, 404u);
  const auto merged = post(c, b + "/enrol", json{{"person_id", enrolled.json()["id"]}}.dump());
  ASSERT_EQ(merged.status, 200u) << merged.body;
  EXPECT_EQ(merged.json()["samples"], 5);
  EXPECT_EQ(c.request(http::verb::delete_, c3).status, 204u);
  EXPECT_EQ(c.request(http::verb::delete_, c3).status, 404u);
  EXPECT_TRUE(c.get("/api/v1/strangers").json()["strangers"].empty());
}

TEST_F(ApiStrangers, PurgeByAgeOrAllAndRetentionAtStart) {
  const auto expired = seed_stranger(40, 1, 1.f), week = seed_stranger(7, 1, 0.f), today = seed_stranger(0, 1, 0.5f);
  RunningApp app(json{{"recognition", {{"strangers", {{"retention_days", 30}}}}}}, dir_);
  HttpClient c(app.port());
  // The start-up purge runs off the I/O threads: give it a moment.
  for (int i = 0; i < 100 && c.get("/api/v1/strangers/" + std::to_string(expired)).status != 404; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_EQ(c.get("/api/v1/strangers/" + std::to_string(expired)).status, 404u);
  EXPECT_EQ(c.get("/api/v1/strangers").json()["strangers"].size(), 2u);

  EXPECT_EQ(post(c, "/api/v1/strangers/purge", json{{"not_seen_for_days", "a week"}}.dump()).status, 400u);
  EXPECT_EQ(post(c, "/api/v1/strangers/purge", json{{"not_seen_for_days", -1}}.dump()).status, 400u);
  EXPECT_EQ(post(c, "/api/v1/strangers/purge", json{{"older", 1}}.dump()).status, 400u);
  EXPECT_EQ(post(c, "/api/v1/strangers/purge", "[1,").status, 400u);
  const auto by_age = post(c, "/api/v1/strangers/purge", json{{"not_seen_for_days", 3}}.dump());
  ASSERT_EQ(by_age.status, 200u);
  EXPECT_EQ(by_age.json()["deleted"], json::array({week}));
  const auto all = c.request(http::verb::post, "/api/v1/strangers/purge");
  ASSERT_EQ(all.status, 200u);
  EXPECT_EQ(all.json()["deleted"], json::array({today}));
  EXPECT_TRUE(c.get("/api/v1/strangers").json()["strangers"].empty());
}

TEST_F(ApiStrangers, TheServerGroupsFacesNobodyEnrolledAndOneCanBeEnrolled) {
  // Drawn faces the Haar cascade finds; nobody enrolled, so every settled track is a stranger.
  RunningApp app(json{{"source", {{"spec", "synthetic?width=640&height=480&fps=30"}}},
                      {"detector", {{"method", "haar"}}},
                      {"recognition", {{"strangers", {{"enabled", true}}}}}},
                 dir_);
  HttpClient c(app.port());
  json strangers = json::array();
  for (int i = 0; i < 600 && strangers.empty(); ++i) {
    strangers = c.get("/api/v1/strangers").json()["strangers"];
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ASSERT_FALSE(strangers.empty()) << "no stranger grouped in 30 s";
  EXPECT_EQ(c.get("/api/v1/strangers").json()["enabled"], true);
  const auto first = strangers[0];
  EXPECT_GE(first["times_seen"].get<int>(), 1);
  ASSERT_FALSE(first["thumbnails"].empty());
  const auto png = c.get(first["thumbnails"][0]["href"].get<std::string>());
  EXPECT_EQ(png.status, 200u);
  EXPECT_EQ(png.body.substr(1, 3), "PNG");
  const auto enrolled = post(c, "/api/v1/strangers/" + std::to_string(first["id"].get<int>()) + "/enrol", json{{"name", "Visitor"}}.dump());
  ASSERT_EQ(enrolled.status, 201u) << enrolled.body;
  EXPECT_GE(enrolled.json()["samples"].get<int>(), 1);
}

}  // namespace
