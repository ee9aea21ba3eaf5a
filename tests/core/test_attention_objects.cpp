// Afroze & Hoque's object detector on a generated scene with known rectangles, and the object
// registry's validation, stable ids and left-to-right numbering.
#include <minder/core/attention/object_detector.hpp>
#include <minder/core/attention/object_registry.hpp>

#include <opencv2/imgproc.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <random>
#include <thread>

namespace a = minder::core::attention;

namespace {

cv::Mat scene_with(const std::vector<cv::Rect>& rects) {
  cv::Mat img(480, 640, CV_8UC3, cv::Scalar(60, 70, 80));
  cv::Mat noise(img.size(), CV_8UC3);
  cv::randn(noise, 0, 4);
  img += noise;
  int shade = 150;
  for (const auto& r : rects) {
    cv::rectangle(img, r, cv::Scalar(shade, shade + 20, 255 - shade), cv::FILLED);
    shade += 30;
  }
  return img;
}

a::ObjectSpec spec(std::string name, std::optional<cv::Rect2f> box, std::optional<double> bearing,
                  double width = 10.0, std::optional<double> range = std::nullopt) {
  a::ObjectSpec s;
  s.name = std::move(name);
  s.box = box;
  s.bearing_deg = bearing;
  s.width_deg = width;
  s.range_m = range;
  return s;
}

a::ObjectPatch rename(std::string name) {
  a::ObjectPatch p;
  p.name = std::move(name);
  return p;
}

const a::ValidationError& error_of(const a::ObjectResult& r) { return std::get<a::ValidationError>(r); }

}  // namespace

TEST(ObjectDetector, FindsKnownRectanglesLeftToRight) {
  cv::setRNGSeed(7);
  const std::vector<cv::Rect> truth{{400, 200, 90, 120}, {60, 150, 110, 80}, {240, 260, 70, 70}};
  std::vector<cv::Rect> drawn = truth;
  drawn.push_back({550, 40, 6, 6});  // below the area bound
  const auto boxes = a::detect_objects(scene_with(drawn));
  ASSERT_EQ(boxes.size(), 3u);
  const std::vector<cv::Rect> sorted{truth[1], truth[2], truth[0]};
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(boxes[i].x, sorted[i].x, 8) << i;
    EXPECT_NEAR(boxes[i].y, sorted[i].y, 8) << i;
    EXPECT_NEAR(boxes[i].br().x, sorted[i].br().x, 8) << i;
    EXPECT_NEAR(boxes[i].br().y, sorted[i].br().y, 8) << i;
  }
}

TEST(ObjectDetector, AreaBoundsAndEmptyScenes) {
  cv::setRNGSeed(8);
  EXPECT_TRUE(a::detect_objects(cv::Mat()).empty());
  EXPECT_TRUE(a::detect_objects(scene_with({})).empty());
  a::ObjectDetectorParams small_only;
  // The 110x80 box (8800 px²) is above this upper bound, the 50x50 one below it.
  small_only.max_area_fraction = 5000.0 / (640.0 * 480.0);
  const auto boxes = a::detect_objects(scene_with({{60, 150, 110, 80}, {240, 260, 50, 50}}), small_only);
  ASSERT_EQ(boxes.size(), 1u);
  EXPECT_NEAR(boxes[0].x, 240, 8);
}

TEST(ObjectRegistry, ValidatesSpecsWithTheOffendingField) {
  a::ObjectRegistry reg;
  EXPECT_EQ(error_of(reg.add(spec("", std::nullopt, 0.0))).field, "name");
  EXPECT_EQ(error_of(reg.add(spec(std::string(65, 'x'), std::nullopt, 0.0))).field, "name");
  EXPECT_EQ(error_of(reg.add(spec("cup", std::nullopt, std::nullopt))).field, "box");
  EXPECT_EQ(error_of(reg.add(spec("cup", cv::Rect2f(0, 0, 10, 10), 5.0))).field, "box");
  EXPECT_EQ(error_of(reg.add(spec("cup", cv::Rect2f(0, 0, 0, 10), std::nullopt))).field, "box");
  EXPECT_EQ(error_of(reg.add(spec("cup", cv::Rect2f(-1, 0, 5, 10), std::nullopt))).field, "box");
  EXPECT_EQ(error_of(reg.add(spec("cup", std::nullopt, 200.0))).field, "bearing_deg");
  EXPECT_EQ(error_of(reg.add(spec("cup", std::nullopt, std::nan("")))).field, "bearing_deg");
  EXPECT_EQ(error_of(reg.add(spec("cup", std::nullopt, 10.0, 0.0))).field, "width_deg");
  EXPECT_EQ(error_of(reg.add(spec("cup", std::nullopt, 10.0, 10.0, -2.0))).field, "range_m");
  EXPECT_THAT(error_of(reg.add(spec("cup", std::nullopt, 10.0, 10.0, 500.0))).message, testing::HasSubstr("(0, 100]"));
  EXPECT_TRUE(reg.list().empty());
}

TEST(ObjectRegistry, AddGetPatchRemove) {
  a::ObjectRegistry reg;
  const auto cup = std::get<a::SceneObject>(reg.add(spec("cup", std::nullopt, 20.0)));
  const auto book = std::get<a::SceneObject>(reg.add(spec("book", std::nullopt, -20.0, 15.0, 2.0)));
  EXPECT_EQ(cup.id, "obj-1");
  EXPECT_EQ(book.id, "obj-2");
  EXPECT_EQ(book.number, 1);  // left of the cup
  EXPECT_EQ(reg.get("obj-1")->number, 2);
  EXPECT_FALSE(reg.get("obj-9"));

  auto patched = reg.patch("obj-1", [] { auto p = rename("mug"); p.bearing_deg = -40.0; return p; }());
  ASSERT_TRUE(patched);
  EXPECT_EQ(std::get<a::SceneObject>(*patched).name, "mug");
  EXPECT_EQ(std::get<a::SceneObject>(*patched).number, 1);  // now leftmost
  EXPECT_EQ(error_of(*reg.patch("obj-1", [] { a::ObjectPatch p; p.width_deg = 0.0; return p; }())).field,
            "width_deg");
  EXPECT_EQ(reg.get("obj-1")->width_deg, 10.0);  // a refused patch changes nothing
  // Switching to a box drops the bearing.
  patched = reg.patch("obj-1", [] { a::ObjectPatch p; p.box = cv::Rect2f(10, 10, 20, 20); return p; }());
  EXPECT_FALSE(std::get<a::SceneObject>(*patched).bearing_deg);
  EXPECT_FALSE(std::get<a::SceneObject>(*patched).azimuth_deg);  // no scene size yet
  reg.set_scene_size({640, 480});
  EXPECT_LT(*reg.get("obj-1")->azimuth_deg, -20.0);
  EXPECT_FALSE(reg.patch("obj-9", {}));

  EXPECT_EQ(reg.remove("obj-2"), a::RemoveOutcome::removed);
  EXPECT_EQ(reg.remove("obj-2"), a::RemoveOutcome::not_found);
  EXPECT_EQ(reg.list().size(), 1u);
}

TEST(ObjectRegistry, DetectedObjectsKeepTheirIdsAndAreListedWithRegistered) {
  a::ObjectRegistry reg(60.0);
  (void)reg.add(spec("door", std::nullopt, 0.0));
  reg.set_detected({{40, 100, 80, 80}, {500, 100, 80, 80}}, {640, 480});
  auto all = reg.list();
  ASSERT_EQ(all.size(), 3u);
  EXPECT_EQ(all[0].id, "det-1");
  EXPECT_EQ(all[1].id, "obj-1");
  EXPECT_EQ(all[2].id, "det-2");
  EXPECT_EQ(all[2].number, 3);
  EXPECT_STREQ(a::to_string(all[0].source), "detected");
  // The scene camera's 60 degree field of view: the right box centre (540 px) is at atan(220/554).
  EXPECT_NEAR(*all[2].azimuth_deg, std::atan(220.0 / (320.0 / std::tan(30.0 * CV_PI / 180.0))) * 180.0 / CV_PI, 0.3);

  ASSERT_TRUE(reg.patch("det-2", rename("chair")));
  EXPECT_EQ(error_of(*reg.patch("det-2", [] { a::ObjectPatch p; p.bearing_deg = 5.0; return p; }())).field, "id");
  EXPECT_EQ(reg.remove("det-2"), a::RemoveOutcome::read_only);

  // Moved a little, one gone, one new: the survivor keeps its id and name.
  reg.set_detected({{505, 104, 80, 80}, {250, 300, 60, 60}}, {640, 480});
  all = reg.list();
  ASSERT_EQ(all.size(), 3u);
  EXPECT_EQ(all[0].id, "det-3");  // centre 280 px: just left of straight ahead
  EXPECT_EQ(all[1].id, "obj-1");
  EXPECT_EQ(all[2].id, "det-2");
  EXPECT_EQ(all[2].name, "chair");
}

TEST(ObjectRegistry, ConcurrentUseIsSafe) {
  a::ObjectRegistry reg;
  std::thread writer([&reg] {
    for (int i = 0; i < 200; ++i) (void)reg.add(spec(std::to_string(i), std::nullopt, (i % 90) * 1.0));
  });
  std::thread detector([&reg] {
    for (int i = 0; i < 200; ++i) reg.set_detected({{i % 500, 10, 40, 40}}, {640, 480});
  });
  for (int i = 0; i < 200; ++i) (void)reg.snapshot();
  writer.join();
  detector.join();
  EXPECT_EQ(reg.list().size(), 201u);
}
