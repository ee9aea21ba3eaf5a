// The control loop's device view: what the recording decorator logs per frame is what the replay
// view answers, in order; extra questions count as divergences; watchdog stalls are carried over;
// a recording without the laser's obstacles replays them as unknown.
#include <gtest/gtest.h>

#include <limits>

#include <minder/server/control/control_loop.hpp>
#include <minder/server/record/device_view.hpp>

namespace {

using namespace minder::server;

// A robot whose answers change with every question, so order matters.
class CountingDevices final : public ControlDevices {
 public:
  std::optional<std::string> link_fault() override {
    return ++n_ % 2 ? std::nullopt : std::optional<std::string>("device lost: ptz");
  }
  PanTilt ptz_position() override { return {static_cast<double>(++n_), std::nullopt}; }
  std::optional<double> aim_laser(std::optional<double> b) override { return b ? std::optional(*b + ++n_) : std::nullopt; }
  bool laser_stale(std::chrono::milliseconds) override { return ++n_ % 2 == 0; }
  std::optional<SonarNearest> sonar_nearest() override {
    SonarNearest s{};
    s[3] = 0.25 * ++n_;
    return s;
  }
  DriveCommands commanded() override { return {1.0 * ++n_, -2.0, 0.25, -0.5}; }
  // Before the first scan (odd calls: no scan yet, an infinite age), then a scan with one echo.
  std::optional<minder::core::control::LaserObstacleView> laser_obstacles(
      const std::optional<minder::core::control::PolarPoint>&, const std::vector<minder::core::control::PolarPoint>&,
      const minder::core::control::LaserObstacleParams&) override {
    minder::core::control::LaserObstacleView v{{}, std::numeric_limits<double>::infinity()};
    if (++n_ % 2 == 0) v.sectors[2] = 0.5 * n_, v.age_s = 0.05;
    return v;
  }
  void safe_stop(const std::string&) override { ++stops; }
  void ptz_drive(double, double) override {}
  void ptz_move_to(double, double) override {}
  void set_wheels(double, double) override {}
  int stops = 0;

 private:
  int n_ = 0;
};

TEST(DeviceView, ReplayAnswersWhatTheRecordedLoopWasTold) {
  auto live = std::make_shared<CountingDevices>();
  RecordingDeviceView rec(live);
  const auto f1 = rec.link_fault(), f2 = rec.link_fault();
  const auto p = rec.ptz_position();
  const auto d = rec.aim_laser(10.0);
  const auto none = rec.aim_laser(std::nullopt);
  const bool stale = rec.laser_stale(std::chrono::milliseconds(600));
  const auto sonar = rec.sonar_nearest();
  const auto told = rec.commanded();
  rec.safe_stop(std::string(kPerceptionStall));
  EXPECT_EQ(live->stops, 1);  // commands still reach the robot
  const auto frame = rec.take_frame();
  EXPECT_TRUE(rec.take_frame().empty());

  ReplayDeviceView replay;
  replay.set_frame(nlohmann::json::parse(frame.dump()));  // through text, as on disk
  EXPECT_EQ(replay.stalls(), 1u);
  EXPECT_EQ(replay.link_fault(), f1);
  EXPECT_EQ(replay.link_fault(), f2);
  const auto rp = replay.ptz_position();
  EXPECT_EQ(rp.pan_deg, p.pan_deg);
  EXPECT_EQ(rp.tilt_deg, p.tilt_deg);
  EXPECT_EQ(replay.aim_laser(10.0), d);
  EXPECT_EQ(replay.aim_laser(std::nullopt), none);
  EXPECT_EQ(replay.laser_stale(std::chrono::milliseconds(600)), stale);
  EXPECT_EQ(replay.sonar_nearest(), sonar);
  const auto rt = replay.commanded();
  EXPECT_EQ(rt.pan_dps, told.pan_dps);
  EXPECT_EQ(rt.tilt_dps, told.tilt_dps);
  EXPECT_EQ(rt.left, told.left);
  EXPECT_EQ(rt.right, told.right);
  EXPECT_EQ(replay.divergences(), 0u);

  // A question the recorded loop never asked on this frame.
  EXPECT_EQ(replay.ptz_position().pan_deg, std::nullopt);
  EXPECT_EQ(replay.divergences(), 1u);
  replay.set_frame(nullptr);
  EXPECT_EQ(replay.stalls(), 0u);
}

TEST(DeviceView, TheLaserObstaclesReplayAsRecordedAndAreNothingInOlderRecordings) {
  RecordingDeviceView rec(std::make_shared<CountingDevices>());
  const auto before_scan = rec.laser_obstacles(std::nullopt, {}, {});
  const auto scanned = rec.laser_obstacles(std::nullopt, {}, {});
  const auto frame = rec.take_frame();

  ReplayDeviceView replay;
  replay.set_frame(nlohmann::json::parse(frame.dump()));
  const auto a = replay.laser_obstacles(std::nullopt, {}, {}), b = replay.laser_obstacles(std::nullopt, {}, {});
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->age_s, before_scan->age_s);  // infinite: stale, not free, after the replay too
  EXPECT_EQ(a->sectors, before_scan->sectors);
  EXPECT_DOUBLE_EQ(b->age_s, scanned->age_s);
  EXPECT_EQ(b->sectors, scanned->sectors);
  EXPECT_EQ(replay.divergences(), 0u);
  EXPECT_FALSE(replay.laser_obstacles(std::nullopt, {}, {}));  // asked once more than recorded
  EXPECT_EQ(replay.divergences(), 1u);

  // A frame of a loop that never asked: nothing known, and not a divergence.
  replay.set_frame(nlohmann::json{{"sonar", nlohmann::json::array({nullptr})}});
  EXPECT_FALSE(replay.laser_obstacles(std::nullopt, {}, {}));
  EXPECT_EQ(replay.divergences(), 1u);
}

TEST(DeviceView, TheLaserPeopleTheLoopDecidedOnReplayAsRecorded) {
  RecordingDeviceView rec(std::make_shared<CountingDevices>());
  const LaserPersons seen{{7, -12.5, 1.8, 1, minder::core::Role::master, false},
                          {9, 30.0, 2.4, std::nullopt, minder::core::Role::stranger, true}};
  EXPECT_EQ(rec.people_seen(seen)->size(), 2u);  // live: passed through
  EXPECT_FALSE(rec.people_seen(std::nullopt));   // none fresh on the second decision
  const auto frame = rec.take_frame();

  ReplayDeviceView replay;
  replay.set_frame(nlohmann::json::parse(frame.dump()));
  // Whatever the replay's own people tracker would say, the recorded answers come back in order.
  const auto first = replay.people_seen(std::nullopt);
  ASSERT_TRUE(first);
  ASSERT_EQ(first->size(), 2u);
  EXPECT_EQ((*first)[0].id, 7);
  EXPECT_DOUBLE_EQ((*first)[0].bearing_deg, -12.5);
  EXPECT_DOUBLE_EQ((*first)[0].range_m, 1.8);
  EXPECT_EQ((*first)[0].person_id, 1);
  EXPECT_EQ((*first)[0].role, minder::core::Role::master);
  EXPECT_FALSE((*first)[0].in_doubt);
  EXPECT_EQ((*first)[1].person_id, std::nullopt);
  EXPECT_TRUE((*first)[1].in_doubt);
  EXPECT_FALSE(replay.people_seen(seen));
  EXPECT_EQ(replay.divergences(), 0u);
  EXPECT_FALSE(replay.people_seen(seen));  // never asked a third time live
  EXPECT_EQ(replay.divergences(), 1u);
}

}  // namespace
