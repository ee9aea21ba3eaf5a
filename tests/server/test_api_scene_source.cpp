// attention.objects.scene_source on a real server: a second frame source (an image directory
// showing three boxes on a table) feeds the detected objects of /api/v1/objects.
#include "support/app_fixture.hpp"
#include "support/http_client.hpp"
#include "support/hw_wait.hpp"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace {

using minder::test::eventually;
using minder::test::HttpClient;
using minder::test::RunningApp;
using nlohmann::json;

// A scene image with three filled boxes, left to right, and its folder (removed on destruction).
class SceneDir {
 public:
  SceneDir() : dir_(std::filesystem::temp_directory_path() / ("minder-scene-" + std::to_string(::getpid()))) {
    std::filesystem::create_directories(dir_);
    cv::Mat img(240, 320, CV_8UC3, cv::Scalar(90, 90, 90));
    for (int x : {30, 130, 230}) cv::rectangle(img, cv::Rect(x, 120, 50, 60), cv::Scalar(230, 230, 230), cv::FILLED);
    cv::imwrite((dir_ / "0001.png").string(), img);
  }
  ~SceneDir() { std::filesystem::remove_all(dir_); }
  [[nodiscard]] std::string spec() const { return "images:" + dir_.string() + "?fps=20&loop=1"; }

 private:
  std::filesystem::path dir_;
};

json detected(HttpClient& c) {
  json out = json::array();
  const json all = c.get("/api/v1/objects").json();
  for (const auto& o : all["objects"])
    if (o["source"] == "detected") out.push_back(o);
  return out;
}

TEST(ApiSceneSource, DetectsObjectsOnTheSceneCameraAndStopsWhenUnset) {
  SceneDir scene;
  RunningApp app(json{{"attention", {{"objects", {{"scene_source", scene.spec()}, {"detect_every", 2}}}}}});
  HttpClient c(app.port());
  ASSERT_TRUE(eventually([&] { return detected(c).size() == 3; })) << c.get("/api/v1/objects").body;
  const json objects = detected(c);
  EXPECT_LT(objects[0]["box"][0].get<double>(), objects[1]["box"][0].get<double>());
  EXPECT_LT(objects[1]["box"][0].get<double>(), objects[2]["box"][0].get<double>());
  // The scene camera looks the way the robot does: the left box is to the left of straight ahead.
  EXPECT_LT(objects[0]["azimuth_deg"].get<double>(), 0.0);
  EXPECT_GT(objects[2]["azimuth_deg"].get<double>(), 0.0);

  const json scene_status = c.get("/api/v1/status").json()["source"]["scene"];
  EXPECT_EQ(scene_status["state"], "running");
  EXPECT_GE(scene_status["detections"].get<int>(), 1);

  const auto off = c.patch_json("/api/v1/config", json{{"attention", {{"objects", {{"scene_source", nullptr}}}}}});
  ASSERT_EQ(off.status, 200u) << off.body;
  EXPECT_TRUE(eventually([&] { return !c.get("/api/v1/status").json()["source"].contains("scene"); }));
}

TEST(ApiSceneSource, AWiderFieldOfViewWidensTheBearings) {
  SceneDir scene;
  RunningApp app(json{{"attention", {{"objects", {{"scene_source", scene.spec()}, {"scene_hfov_deg", 40}}}}}});
  HttpClient c(app.port());
  ASSERT_TRUE(eventually([&] { return detected(c).size() == 3; }));
  const double narrow = detected(c)[0]["azimuth_deg"].get<double>();
  const auto wide = c.patch_json("/api/v1/config", json{{"attention", {{"objects", {{"scene_hfov_deg", 120}}}}}});
  ASSERT_EQ(wide.status, 200u) << wide.body;
  EXPECT_TRUE(eventually([&] { return detected(c).size() == 3 && detected(c)[0]["azimuth_deg"].get<double>() < narrow - 5; }));
}

TEST(ApiSceneSource, BadScenesAreRefusedWithTheKey) {
  RunningApp app;
  HttpClient c(app.port());
  auto patch = [&](const json& objects) {
    return c.patch_json("/api/v1/config", json{{"attention", {{"objects", objects}}}});
  };
  const auto bad_spec = patch({{"scene_source", "floppy:0"}});
  EXPECT_EQ(bad_spec.status, 400u);
  EXPECT_NE(bad_spec.body.find("attention.objects.scene_source"), std::string::npos) << bad_spec.body;
  const auto both = patch({{"scene_source", "synthetic"}, {"detect", true}});
  EXPECT_EQ(both.status, 400u);
  EXPECT_NE(both.body.find("attention.objects.scene_source"), std::string::npos) << both.body;
  EXPECT_TRUE(c.get("/api/v1/config").json()["attention"]["objects"]["scene_source"].is_null());
}

}  // namespace
