// People, samples, the master and identity corrections on a real server, with photos the test
// draws (core/source/drawn_face.hpp) and a synthetic source whose faces the tracker follows.
#include "support/app_fixture.hpp"
#include "support/http_client.hpp"
#include "support/people_client.hpp"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <thread>

namespace {

using minder::test::create_person;
using minder::test::HttpClient;
using minder::test::jpeg_with_faces;
using minder::test::RunningApp;
using nlohmann::json;
namespace http = boost::beast::http;

TEST(ApiPeople, CreateListPatchDeleteAndPersistAcrossRestart) {
  const auto dir = std::filesystem::temp_directory_path() / ("minder-people-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::int64_t ada = 0;
  {
    RunningApp app(json::object(), dir);
    HttpClient c(app.port());
    ada = create_person(c, "Ada", "master");
    const auto bob = create_person(c, "Bob");
    EXPECT_EQ(c.get("/api/v1/people").json()["people"].size(), 2u);
    EXPECT_EQ(c.get("/api/v1/master").json()["person"]["name"], "Ada");
    const auto renamed = c.request(http::verb::patch, "/api/v1/people/" + std::to_string(bob), json{{"name", "Robert"}}.dump());
    EXPECT_EQ(renamed.json()["name"], "Robert");
    EXPECT_EQ(c.request(http::verb::post, "/api/v1/people", json{{"name", "Ada"}}.dump()).status, 409u);
    EXPECT_EQ(c.request(http::verb::delete_, "/api/v1/people/" + std::to_string(bob)).status, 204u);
    EXPECT_EQ(c.get("/api/v1/people/" + std::to_string(bob)).status, 404u);
  }
  RunningApp again(json::object(), dir);
  HttpClient c(again.port());
  const auto people = c.get("/api/v1/people").json()["people"];
  ASSERT_EQ(people.size(), 1u);
  EXPECT_EQ(people[0]["id"], ada);
  EXPECT_EQ(people[0]["role"], "master");
  again.stop();
  std::filesystem::remove_all(dir);
}

TEST(ApiPeople, BadPeopleRequestsAreRejected) {
  RunningApp app;
  HttpClient c(app.port());
  auto post = [&](const std::string& body, const std::string& type = "application/json") {
    return c.request(http::verb::post, "/api/v1/people", body, type);
  };
  EXPECT_EQ(post(json{{"role", "known"}}.dump()).json()["error"]["field"], "name");
  EXPECT_EQ(post(json{{"name", 7}}.dump()).json()["error"]["field"], "name");
  EXPECT_EQ(post(json{{"name", "X"}, {"role", "boss"}}.dump()).json()["error"]["field"], "role");
  EXPECT_EQ(post(json{{"name", "X"}, {"age", 3}}.dump()).json()["error"]["field"], "age");
  EXPECT_EQ(post("{\"name\":").status, 400u);
  EXPECT_EQ(post("name=X", "text/plain").status, 415u);
  EXPECT_EQ(c.get("/api/v1/people/abc").status, 404u);
  EXPECT_EQ(c.get("/api/v1/people/999").status, 404u);
  EXPECT_TRUE(c.get("/api/v1/people").json()["people"].empty());
}

TEST(ApiPeople, SamplesNeedExactlyOneGoodFaceAndNothingElseIsStored) {
  RunningApp app;
  HttpClient c(app.port());
  const auto id = create_person(c, "Ada");
  const std::string samples = "/api/v1/people/" + std::to_string(id) + "/samples";
  const auto ok = c.request(http::verb::post, samples, jpeg_with_faces(1), "image/jpeg");
  ASSERT_EQ(ok.status, 201u) << ok.body;
  const auto sid = ok.json()["id"].get<std::int64_t>();

  const auto none = c.request(http::verb::post, samples, jpeg_with_faces(0), "image/jpeg");
  EXPECT_EQ(none.status, 422u);
  EXPECT_EQ(none.json()["error"]["code"], "no_face");
  const auto two = c.request(http::verb::post, samples, jpeg_with_faces(2), "image/jpeg");
  EXPECT_EQ(two.status, 422u);
  EXPECT_EQ(two.json()["error"]["code"], "several_faces");
  const auto garbage = c.request(http::verb::post, samples, std::string(5000, 'x'), "image/jpeg");
  EXPECT_EQ(garbage.json()["error"]["code"], "not_an_image");
  std::string truncated = jpeg_with_faces(1);
  truncated.resize(truncated.size() / 3);
  EXPECT_EQ(c.request(http::verb::post, samples, truncated, "image/jpeg").status, 422u);
  EXPECT_EQ(c.request(http::verb::post, samples, "{}", "application/json").status, 415u);
  EXPECT_EQ(c.request(http::verb::post, "/api/v1/people/999/samples", jpeg_with_faces(1), "image/jpeg").status, 404u);

  const auto list = c.get(samples).json()["samples"];
  ASSERT_EQ(list.size(), 1u);
  EXPECT_EQ(c.get("/api/v1/people/" + std::to_string(id)).json()["samples"], 1);
  const auto image = c.get(samples + "/" + std::to_string(sid) + "/image");
  EXPECT_EQ(image.status, 200u);
  EXPECT_EQ(image.headers.at("Content-Type"), "image/jpeg");
  EXPECT_EQ(image.body, jpeg_with_faces(1));
  EXPECT_EQ(c.request(http::verb::delete_, samples + "/" + std::to_string(sid)).status, 204u);
  EXPECT_TRUE(c.get(samples).json()["samples"].empty());
}

TEST(ApiPeople, HugeUploadsAreRefusedWith413) {
  RunningApp app(json{{"api", {{"max_body_bytes", 100000}}}});
  HttpClient c(app.port());
  const auto id = create_person(c, "Ada");
  const auto r = c.request(http::verb::post, "/api/v1/people/" + std::to_string(id) + "/samples",
                           std::string(200000, '\xff'), "image/jpeg");
  EXPECT_EQ(r.status, 413u);
  EXPECT_TRUE(c.get("/api/v1/people/" + std::to_string(id) + "/samples").json()["samples"].empty());
}

// The synthetic source draws faces the Haar cascade accepts (the default fused detector also
// wants dlib's HOG to agree, which drawn faces do not satisfy): capture samples from a live
// track, correct its identity, and make it the follow target.
TEST(ApiPeople, LiveTrackSamplesCorrectionsAndMaster) {
  RunningApp app(json{{"source", {{"spec", "synthetic?width=640&height=480&fps=30"}}}, {"detector", {{"method", "haar"}}}});
  HttpClient c(app.port());
  const auto id = create_person(c, "Ada");
  json last;
  auto confirmed_track = [&] {
    for (int i = 0; i < 400; ++i) {
      last = c.get("/api/v1/tracks").json();
      for (const auto& t : last["tracks"])
        if (t["state"] == "confirmed") return t["id"].get<int>();
      std::this_thread::sleep_for(std::chrono::milliseconds(30));
    }
    return -1;
  };
  // The drawn faces bounce and cross, so a track may end mid-request: each step is retried on
  // a fresh track a few times, and must succeed on one of them.
  minder::test::HttpResult capture;
  int track = -1;
  for (int attempt = 0; attempt < 4; ++attempt) {
    track = confirmed_track();
    ASSERT_GE(track, 0) << "no confirmed track on the synthetic source: " << last.dump();
    capture = c.request(http::verb::post, "/api/v1/people/" + std::to_string(id) + "/samples/from-track",
                        json{{"track_id", track}, {"count", 3}}.dump());
    if (capture.status != 422u) break;
  }
  ASSERT_EQ(capture.status, 201u) << capture.body;
  EXPECT_EQ(capture.json()["samples"].size(), 3u);
  EXPECT_EQ(c.get("/api/v1/people/" + std::to_string(id)).json()["samples"], 3);
  EXPECT_EQ(c.request(http::verb::post, "/api/v1/people/" + std::to_string(id) + "/samples/from-track",
                      json{{"track_id", 9999}}.dump()).status, 404u);

  bool labelled = false;
  for (int attempt = 0; attempt < 4 && !labelled; ++attempt) {
    track = confirmed_track();
    const auto fix = c.request(http::verb::post, "/api/v1/tracks/" + std::to_string(track) + "/identity",
                               json{{"person_id", id}}.dump());
    if (fix.status == 404u) continue;  // the track ended before the request arrived
    ASSERT_EQ(fix.status, 200u) << fix.body;
    for (int i = 0; i < 100 && !labelled; ++i) {
      last = c.get("/api/v1/tracks").json();
      bool present = false;
      for (const auto& t : last["tracks"]) {
        if (t["id"] != track) continue;
        present = true;
        labelled = t["identity"]["name"] == "Ada" && t["identity"]["person_id"] == id;
      }
      if (!present) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }
  EXPECT_TRUE(labelled) << last.dump();

  const auto master = c.request(http::verb::put, "/api/v1/master", json{{"track_id", confirmed_track()}}.dump());
  EXPECT_EQ(master.status, 200u) << master.body;
  EXPECT_TRUE(master.json()["track_id"].is_number());
  EXPECT_TRUE(master.json()["laser_track_id"].is_null()) << master.body;  // a face track, not a laser person
  EXPECT_TRUE(c.get("/api/v1/master").json()["laser_track_id"].is_null());
  EXPECT_EQ(c.request(http::verb::put, "/api/v1/master", json{{"track_id", 1}, {"person_id", id}}.dump()).status, 400u);
  const auto by_person = c.request(http::verb::put, "/api/v1/master", json{{"person_id", id}}.dump());
  EXPECT_EQ(by_person.json()["person"]["name"], "Ada");
}

}  // namespace
