// The people service end to end on a simulated SCIP 2.0 laser behind a pty (the real driver):
// it tracks the standing person the simulator renders, pairs the person with a face at its
// bearing and carries the face's identity, holds it once the face is gone, takes a contradicting
// identity, keeps it by the person's clothes past the face's hold (people.body_appearance), caps
// the stream's rate and reports "off" when disabled.
#include <minder/api/broadcaster.hpp>
#include <minder/hardware/devices.hpp>
#include <minder/hardware/sim/laser_devices.hpp>
#include <minder/server/people/people_service.hpp>

#include <boost/asio/thread_pool.hpp>
#include <opencv2/imgproc.hpp>
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <numbers>
#include <thread>

#include "support/hw_wait.hpp"
#include "support/standing_person.hpp"

namespace {

namespace hw = minder::hw;
using minder::server::PeopleService;
using minder::server::PeopleSettings;
using nlohmann::json;

constexpr double kHfov = 60.0;
constexpr int kWidth = 640;
const Eigen::Vector2d& kPerson = minder::test::kStandingPerson;
constexpr auto world = minder::test::standing_person_world;

// A confirmed face track whose box centre lies at `bearing_deg` from the robot (head at pan 0).
minder::core::Track face_at(int id, double bearing_deg, std::optional<std::int64_t> person, std::string name) {
  const double f = (kWidth / 2.0) / std::tan(kHfov / 2.0 * std::numbers::pi / 180.0);
  const double cx = kWidth / 2.0 + f * std::tan(-bearing_deg * std::numbers::pi / 180.0);
  minder::core::Track t;
  t.id = id;
  t.box = cv::Rect2f(static_cast<float>(cx - 20.0), 100.f, 40.f, 40.f);
  t.state = minder::core::TrackState::confirmed;
  t.identity.person_id = person;
  t.identity.name = std::move(name);
  t.identity.role = minder::core::Role::master;
  t.identity.share = 0.9;
  return t;
}

minder::core::FrameResult frame_with(std::vector<minder::core::Track> tracks) {
  minder::core::FrameResult r;
  r.width = kWidth;
  r.height = 480;
  r.tracks = std::move(tracks);
  return r;
}

// The camera's view of a person in a red shirt and blue jeans under the face box `face` (whether
// or not the face itself is in view: the body is drawn the same).
cv::Mat dressed_under(const cv::Rect2f& face) {
  cv::Mat img(480, kWidth, CV_8UC3, cv::Scalar(175, 180, 180));
  const int cx = static_cast<int>(face.x + face.width / 2), top = static_cast<int>(face.y + face.height);
  cv::rectangle(img, cv::Rect(cx - 45, top, 90, 130), cv::Scalar(40, 30, 170), cv::FILLED);
  cv::rectangle(img, cv::Rect(cx - 38, top + 130, 76, 480), cv::Scalar(130, 80, 40), cv::FILLED);
  return img;
}

class PeopleServiceTest : public ::testing::Test {
 protected:
  void TearDown() override {
    if (service) service->stop();
    if (devices) devices->stop();
    pool.join();
  }

  // The laser's simulator speaking `protocol` ("scip2" or "lms200") renders the standing person.
  void start(PeopleSettings s, const std::string& protocol = "scip2") {
    hw::DevicesConfig c;
    c.laser = hw::LaserConfig{};
    c.laser->driver = "sim";
    c.laser->sim_protocol = protocol;
    c.link = minder::test::fast_link();
    devices = std::make_shared<hw::Devices>(c);
    if (auto* urg = devices->scip2_simulator()) urg->with([](hw::sim::Scip2Device& d) { d.set_range_hook(world); });
    if (auto* sick = devices->lms200_simulator()) sick->with([](hw::sim::Lms200Device& d) { d.set_range_hook(world); });
    devices->start(io.executor());
    broadcaster->add_tap([this](const minder::api::StreamMessage& m) {
      if (m.topic == "persons") ++published;
    });
    s.hfov_deg = kHfov;
    service = PeopleService::create(pool.get_executor(), s, [this] { return devices; }, broadcaster);
    service->start();
  }

  // The one person of the latest message, once `pred` holds for it.
  json person_when(const std::function<bool(const json&)>& pred, const std::function<void()>& each = [] {}) {
    json last;
    EXPECT_TRUE(minder::test::eventually([&] {
      each();
      last = service->snapshot();
      return last["persons"].size() == 1 && pred(last["persons"][0]);
    })) << last.dump().substr(0, 1500);
    return last["persons"].empty() ? json() : last["persons"][0];
  }

  minder::test::IoThread io;
  boost::asio::thread_pool pool{1};
  std::shared_ptr<hw::Devices> devices;
  std::shared_ptr<minder::api::Broadcaster> broadcaster = std::make_shared<minder::api::Broadcaster>();
  std::shared_ptr<PeopleService> service;
  std::atomic<int> published{0};
};

TEST_F(PeopleServiceTest, TracksThePersonAndCarriesTheIdentityOfTheFaceAtItsBearing) {
  start({});
  const json p = person_when([](const json&) { return true; });
  ASSERT_FALSE(p.is_null());
  EXPECT_NEAR(p["position"][0].get<double>(), kPerson.x(), 0.1);
  EXPECT_NEAR(p["position"][1].get<double>(), kPerson.y(), 0.1);
  EXPECT_EQ(p["identity"], nullptr);
  const json msg = service->snapshot();
  EXPECT_EQ(msg["laser"], "scip2");  // the simulator speaks SCIP 2.0 to the real driver
  EXPECT_EQ(msg["scan"]["ranges_m"].size(), 682u);
  EXPECT_GE(msg["legs"].size(), 1u);

  const double bearing = std::atan2(kPerson.y(), kPerson.x()) * 180.0 / std::numbers::pi;
  const json named = person_when(
      [](const json& q) { return q["face_track"] == 5 && q["identity"].is_object(); },
      [&] { service->on_frame(frame_with({face_at(5, bearing + 2.0, 11, "ann")})); });
  EXPECT_EQ(named["identity"]["name"], "ann");
  EXPECT_EQ(named["identity"]["person_id"], 11);
  EXPECT_EQ(named["identity"]["role"], "master");
  EXPECT_EQ(named["identity"]["source"], "face");
  EXPECT_EQ(service->face_track_of(named["id"].get<int>()), std::optional<std::optional<int>>(5));

  // The face leaves the view: the person keeps the identity, held.
  const json held = person_when([](const json& q) { return q["face_track"].is_null(); },
                                [&] { service->on_frame(frame_with({})); });
  EXPECT_EQ(held["identity"]["name"], "ann");
  EXPECT_EQ(held["identity"]["source"], "held");
  EXPECT_EQ(held["id"], named["id"]);

  // A face far off the person's bearing says nothing about it.
  service->on_frame(frame_with({face_at(6, bearing + 40.0, 12, "bob")}));
  const json still = person_when([](const json& q) { return q["identity"]["name"] == "ann"; });
  EXPECT_EQ(still["face_track"], nullptr);

  // Another named face at the bearing replaces the identity.
  const json bob = person_when([](const json& q) { return q["identity"]["name"] == "bob"; },
                               [&] { service->on_frame(frame_with({face_at(7, bearing - 1.0, 12, "bob")})); });
  EXPECT_EQ(bob["face_track"], 7);
}

TEST_F(PeopleServiceTest, BodyAppearanceKeepsTheIdentityPastTheFacesHold) {
  PeopleSettings s;
  s.people.body_appearance = true;
  s.people.identity.identity_hold_s = 1.0;
  start(s);
  (void)person_when([](const json&) { return true; });
  const double bearing = std::atan2(kPerson.y(), kPerson.x()) * 180.0 / std::numbers::pi;
  const auto face = face_at(5, bearing + 2.0, 11, "ann");
  const cv::Mat view = dressed_under(face.box);
  (void)person_when([](const json& q) { return q["identity"].is_object() && q["identity"]["source"] == "face"; },
                    [&] { service->on_frame(frame_with({face}), view); });
  for (int i = 0; i < 5; ++i) service->on_frame(frame_with({face}), view);  // the clothes are learned
  // The face turns away; the body stays in view and re-confirms the identity beyond its hold.
  const json body = person_when([](const json& q) { return q["identity"].is_object() && q["identity"]["source"] == "body"; },
                                [&] { service->on_frame(frame_with({}), view); });
  EXPECT_EQ(body["identity"]["name"], "ann");
  const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(1500);
  while (std::chrono::steady_clock::now() < until) {
    service->on_frame(frame_with({}), view);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  const json kept = person_when([](const json& q) { return q["identity"].is_object(); });
  EXPECT_EQ(kept["identity"]["name"], "ann");
  // The body gone too (someone else's clothes in view), the hold runs out.
  cv::Mat other(480, kWidth, CV_8UC3, cv::Scalar(175, 180, 180));
  const json dropped = person_when([](const json& q) { return q["identity"].is_null(); },
                                   [&] { service->on_frame(frame_with({}), other); });
  EXPECT_TRUE(dropped["identity"].is_null());
}

TEST_F(PeopleServiceTest, TracksThePersonOnAnLms200) {
  start({}, "lms200");
  const json p = person_when([](const json&) { return true; });
  EXPECT_NEAR(p["position"][0].get<double>(), kPerson.x(), 0.1);
  EXPECT_NEAR(p["position"][1].get<double>(), kPerson.y(), 0.1);
  const json msg = service->snapshot();
  EXPECT_EQ(msg["laser"], "lms200");
  EXPECT_EQ(msg["scan"]["ranges_m"].size(), 361u);
}

TEST_F(PeopleServiceTest, StreamIsRateCappedAndDisabledTrackingSaysSo) {
  PeopleSettings s;
  s.people.max_rate_hz = 2.0;
  start(s);
  (void)person_when([](const json&) { return true; });
  const auto seq0 = service->snapshot()["scan"]["seq"].get<std::uint64_t>();
  const int published0 = published.load();
  const auto begun = std::chrono::steady_clock::now();
  ASSERT_TRUE(minder::test::eventually([&] { return service->snapshot()["scan"]["seq"].get<std::uint64_t>() >= seq0 + 15; },
                                       std::chrono::seconds(20)));
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - begun).count();
  const int sent = published.load() - published0;
  // At most one message per 0.8 / max_rate_hz (the cap's slack for scan jitter), plus the first.
  EXPECT_LE(sent, static_cast<int>(elapsed * s.people.max_rate_hz / 0.8) + 1);
  EXPECT_GE(sent, 1);

  s.people.enabled = false;
  s.hfov_deg = kHfov;
  service->configure(s);
  EXPECT_TRUE(minder::test::eventually([&] { return service->snapshot()["enabled"] == false; }));
  EXPECT_TRUE(service->snapshot()["persons"].empty());
}

}  // namespace
