// /api/v1/objects and /api/v1/attention on a real server.
#include "support/app_fixture.hpp"
#include "support/http_client.hpp"

#include <gtest/gtest.h>

namespace {

using minder::test::HttpClient;
using minder::test::RunningApp;
using nlohmann::json;
namespace http = boost::beast::http;

TEST(ApiObjects, RegisterListPatchAndDelete) {
  RunningApp app;
  HttpClient c(app.port());
  const auto cup = c.request(http::verb::post, "/api/v1/objects", json{{"name", "cup"}, {"bearing_deg", -30}}.dump());
  ASSERT_EQ(cup.status, 201u) << cup.body;
  const std::string cup_id = cup.json()["id"];
  const auto book = c.request(http::verb::post, "/api/v1/objects",
                              json{{"name", "book"}, {"box", {10, 20, 30, 40}}}.dump());
  ASSERT_EQ(book.status, 201u) << book.body;

  auto list = c.get("/api/v1/objects").json()["objects"];
  ASSERT_EQ(list.size(), 2u);
  EXPECT_EQ(c.get("/api/v1/objects/" + cup_id).json()["name"], "cup");

  const auto renamed = c.request(http::verb::patch, "/api/v1/objects/" + cup_id, json{{"name", "mug"}}.dump());
  EXPECT_EQ(renamed.status, 200u);
  EXPECT_EQ(renamed.json()["name"], "mug");
  EXPECT_EQ(c.request(http::verb::delete_, "/api/v1/objects/" + cup_id).status, 204u);
  EXPECT_EQ(c.get("/api/v1/objects/" + cup_id).status, 404u);
  EXPECT_EQ(c.get("/api/v1/objects").json()["objects"].size(), 1u);
}

TEST(ApiObjects, BadBodiesAreRejectedAndNothingIsStored) {
  RunningApp app;
  HttpClient c(app.port());
  auto post = [&](const json& body) { return c.request(http::verb::post, "/api/v1/objects", body.dump()); };
  EXPECT_EQ(post({{"bearing_deg", 10}}).json()["error"]["field"], "name");
  EXPECT_EQ(post({{"name", "x"}, {"bearing_deg", "left"}}).json()["error"]["field"], "bearing_deg");
  EXPECT_EQ(post({{"name", "x"}, {"box", {1, 2, 3}}}).json()["error"]["field"], "box");
  EXPECT_EQ(post({{"name", "x"}, {"colour", "red"}}).json()["error"]["field"], "colour");
  const auto both = post({{"name", "x"}, {"box", {1, 2, 3, 4}}, {"bearing_deg", 5}});
  EXPECT_EQ(both.status, 400u);
  EXPECT_EQ(c.request(http::verb::post, "/api/v1/objects", "[1,2", "application/json").status, 400u);
  EXPECT_EQ(c.request(http::verb::post, "/api/v1/objects", "name=x", "text/plain").status, 415u);
  EXPECT_EQ(c.request(http::verb::patch, "/api/v1/objects/obj-99", json{{"name", "y"}}.dump()).status, 404u);
  EXPECT_EQ(c.request(http::verb::delete_, "/api/v1/objects/obj-99").status, 404u);
  EXPECT_TRUE(c.get("/api/v1/objects").json()["objects"].empty());
}

TEST(ApiObjects, AttentionSnapshotAndEventsAnswer) {
  RunningApp app;
  HttpClient c(app.port());
  const json a = c.get("/api/v1/attention").json();
  EXPECT_EQ(a["type"], "attention_state");
  EXPECT_TRUE(a["attention"].is_array());
  const json e = c.get("/api/v1/events?since=0").json();
  EXPECT_TRUE(e["events"].is_array());
  EXPECT_EQ(c.get("/api/v1/events?since=-4").status, 400u);
  EXPECT_EQ(c.get("/api/v1/events?since=abc").json()["error"]["field"], "since");
}

}  // namespace
