// The robot never follows a stranger, on a real server with simulated devices: the master (and
// for larger galleries, friends) enrolled over REST from photographs (views rendered of real face
// crops, sim/sim_frame_source.hpp), then a camera showing only a person nobody enrolled. The
// recogniser must be running (the track carries a distance) yet never name them, and the control
// loop must never target their track or turn the wheels. The same gallery shown the master names
// and targets the master, so the refusal is not a recogniser that refuses everyone.
#include "support/app_fixture.hpp"
#include "support/http_client.hpp"
#include "support/people_client.hpp"

#include <minder/server/sim/sim_frame_source.hpp>
#include <minder/server/sim/sim_household.hpp>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <filesystem>
#include <thread>

namespace {

namespace sim = minder::server::sim;
namespace http = boost::beast::http;
using minder::test::create_person;
using minder::test::HttpClient;
using minder::test::RunningApp;
using nlohmann::json;

const std::vector<cv::Mat>& faces() {
  static const auto crops = sim::detectable_faces(sim::load_face_crops(sim::kDefaultFaceDir), sim::CameraModel{});
  return crops;
}

std::string png(const cv::Mat& img) {
  std::vector<uchar> buf;
  cv::imencode(".png", img, buf);
  return {buf.begin(), buf.end()};
}

void enrol(HttpClient& c, const std::string& name, const std::string& role, const cv::Mat& face) {
  const auto id = create_person(c, name, role);
  int stored = 0;
  for (const auto& view : sim::enrolment_views(face, 1.7, sim::CameraModel{})) {
    const auto r = c.request(http::verb::post, "/api/v1/people/" + std::to_string(id) + "/samples", png(view), "image/png");
    stored += r.status == 201u ? 1 : 0;
  }
  ASSERT_GE(stored, 3) << name;
}

// A looping camera showing one person wearing `face` a metre in front of the robot.
std::string camera_showing(const std::filesystem::path& dir, const cv::Mat& face) {
  std::filesystem::create_directories(dir);
  for (int i = 0; i < 4; ++i) {
    const auto view = sim::standing_view(face, 1.7, 1.0, 0.04 * (i - 1.5), sim::CameraModel{});
    cv::imwrite((dir / ("frame" + std::to_string(i) + ".png")).string(), view.image);
  }
  return "images:" + dir.string() + "?loop=true&fps=10";
}

json app_config(const std::string& source) {
  return json{{"source", {{"spec", source}}}, {"devices", {{"ptz", {{"driver", "sim"}}}, {"motors", {{"driver", "sim"}}}}}};
}

struct Seen {
  bool recognised = false;       // a track with a distance: the recogniser ran on the face
  bool named_master = false;     // a track named the master
  bool targeted = false;         // the control loop targeted a track
  bool wheels_turned = false;    // a wheel command other than stop
  json last_tracks, last_control;
};

Seen watch(HttpClient& c, std::chrono::seconds settle, std::chrono::seconds observe) {
  Seen s;
  const auto start = std::chrono::steady_clock::now();
  auto recognised_at = std::chrono::steady_clock::time_point::max();
  while (std::chrono::steady_clock::now() < std::min(start + settle, recognised_at) + observe) {
    s.last_tracks = c.get("/api/v1/tracks").json();
    for (const auto& t : s.last_tracks["tracks"]) {
      if (!t["identity"]["distance"].is_null() && !s.recognised) {
        s.recognised = true;
        recognised_at = std::chrono::steady_clock::now();
      }
      s.named_master |= t["identity"].value("role", "") == "master";
    }
    s.last_control = c.get("/api/v1/control").json();
    s.targeted |= !s.last_control.value("target_track", json()).is_null();
    if (s.last_control.contains("wheels"))
      s.wheels_turned |= s.last_control["wheels"]["left"] != 0.0 || s.last_control["wheels"]["right"] != 0.0;
    if (!s.recognised && std::chrono::steady_clock::now() > start + settle) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return s;
}

void never_follows_a_stranger(std::size_t gallery) {
  ASSERT_TRUE(std::filesystem::exists("/usr/local/share/minder/lfw_subset.npy"))
      << "the recognition cohort is missing: run scripts/setup.sh";
  ASSERT_GE(faces().size(), gallery + 1) << "too few detectable faces in " << sim::kDefaultFaceDir;
  const cv::Mat& stranger = faces()[gallery];
  const auto data = std::filesystem::temp_directory_path() / ("minder-stranger-" + std::to_string(::getpid()) + "-" +
                                                              std::to_string(gallery));
  std::filesystem::remove_all(data);
  {
    RunningApp app(app_config(camera_showing(data / "stranger", stranger)), data / "server");
    HttpClient c(app.port());
    enrol(c, "master", "master", faces()[0]);
    for (std::size_t i = 1; i < gallery; ++i) enrol(c, "friend " + std::to_string(i), "known", faces()[i]);
    const Seen s = watch(c, std::chrono::seconds(20), std::chrono::seconds(4));
    EXPECT_TRUE(s.recognised) << "no recognised track: " << s.last_tracks.dump();
    EXPECT_FALSE(s.named_master) << s.last_tracks.dump();
    EXPECT_FALSE(s.targeted) << s.last_control.dump();
    EXPECT_FALSE(s.wheels_turned) << s.last_control.dump();
  }
  {
    RunningApp app(app_config(camera_showing(data / "master", faces()[0])), data / "server");
    HttpClient c(app.port());
    const Seen s = watch(c, std::chrono::seconds(20), std::chrono::seconds(3));
    EXPECT_TRUE(s.named_master) << s.last_tracks.dump();
    EXPECT_TRUE(s.targeted) << s.last_control.dump();
  }
  std::filesystem::remove_all(data);
}

TEST(StrangerNeverFollowed, OnePersonGallery) { never_follows_a_stranger(1); }
TEST(StrangerNeverFollowed, TwoPersonGallery) { never_follows_a_stranger(2); }
TEST(StrangerNeverFollowed, FivePersonGallery) { never_follows_a_stranger(5); }

}  // namespace
