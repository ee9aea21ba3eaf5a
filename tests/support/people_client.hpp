// Helpers for the people and enrolment API tests: photos the detector accepts (drawn faces,
// core/source/drawn_face.hpp) and person creation over a real HttpClient.
#pragma once

#include "support/http_client.hpp"

#include <minder/core/source/drawn_face.hpp>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <cstdint>
#include <set>
#include <string>
#include <vector>

namespace minder::test {

// A 480x360 JPEG with `faces` drawn faces side by side.
inline std::string jpeg_with_faces(int faces) {
  cv::Mat img(360, 480, CV_8UC3, cv::Scalar(90, 120, 60));
  for (int i = 0; i < faces; ++i) core::draw_face(img, cv::Point(120 + 240 * i, 180), 110);
  std::vector<uchar> buf;
  cv::imencode(".jpg", img, buf, {cv::IMWRITE_JPEG_QUALITY, 95});
  return {buf.begin(), buf.end()};
}

inline std::int64_t create_person(HttpClient& c, const std::string& name, const std::string& role = "known") {
  const auto r = c.request(http::verb::post, "/api/v1/people", nlohmann::json{{"name", name}, {"role", role}}.dump());
  EXPECT_EQ(r.status, 201u) << r.body;
  return r.json()["id"];
}

// The names of everyone in the gallery.
inline std::set<std::string> person_names(HttpClient& c) {
  const nlohmann::json people = c.get("/api/v1/people").json()["people"];
  std::set<std::string> names;
  for (const auto& p : people) names.insert(p["name"].get<std::string>());
  return names;
}

}  // namespace minder::test
