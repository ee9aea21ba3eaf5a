// Following the master's laser person: which person may be followed (the one carrying the master
// identity, never one in doubt, never when two carry it), where a bearing falls in the image, and
// the ControlLoop over the simulated devices driving toward the master's person with no face in
// view — and holding when that identity is in doubt, when the person is somebody else, or when
// person following is switched off; a person designated to be followed, whoever it is; other
// laser people in the way stop, slow and steer the robot.
#include <gtest/gtest.h>

#include <cmath>

#include <minder/core/control/controller.hpp>
#include <minder/hardware/devices.hpp>
#include <minder/hardware/sim/servo_device.hpp>
#include <minder/server/control/control_loop.hpp>
#include <minder/server/control/person_target.hpp>

#include "support/hw_wait.hpp"
#include "support/sim_devices.hpp"

namespace minder::server {
namespace {

LaserPerson master_at(int id, double bearing, double range, bool in_doubt = false) {
  return {id, bearing, range, 11, core::Role::master, in_doubt};
}

TEST(MasterPerson, TheOnePersonCarryingTheMasterIdentityIsFollowed) {
  LaserPerson stranger{2, -30.0, 1.5, std::nullopt, core::Role::stranger, false};
  LaserPerson friend_{3, 40.0, 2.0, 12, core::Role::known, false};
  const auto m = master_person({stranger, master_at(1, 10.0, 1.2), friend_});
  ASSERT_EQ(m.choice, PersonChoice::follow);
  EXPECT_EQ(m.person->id, 1);
  EXPECT_EQ(master_person({stranger, friend_}).choice, PersonChoice::none);
  EXPECT_EQ(master_person({}).choice, PersonChoice::none);
}

TEST(MasterPerson, AMasterIdentityInDoubtOrOnTwoPeopleIsNotFollowed) {
  EXPECT_EQ(master_person({master_at(1, 10.0, 1.2, true)}).choice, PersonChoice::in_doubt);
  EXPECT_EQ(master_person({master_at(1, 10.0, 1.2), master_at(4, -10.0, 1.4)}).choice, PersonChoice::in_doubt);
}

TEST(ViewOfBearing, IsTheInverseOfTheCameraModel) {
  for (const double pan : {-20.0, 0.0, 15.0})
    for (const double bearing : {-25.0, 0.0, 10.0}) {
      const auto v = view_of_bearing(bearing, pan, 320, 240, 60.0, 90.0);
      EXPECT_NEAR(-(pan + core::control::pixel_to_angle_deg(v.x, 320, 60.0)), bearing, 1e-9);
      EXPECT_DOUBLE_EQ(v.y, 120.0);
      EXPECT_EQ(v.distance_cm, 90.0);
    }
  EXPECT_GT(view_of_bearing(-120.0, 0.0, 320, 240, 60.0, std::nullopt).x, 320.0);  // far right, outside the image
}

core::FrameResult no_faces(double t) {
  core::FrameResult f;
  f.t = t;
  f.width = 320;
  f.height = 240;
  return f;
}

// The loop over the simulated devices (the laser sees a wall 3 m away), fed frames without faces
// and the given laser people before each.
struct PersonRig {
  explicit PersonRig(ControlParams p = {}) : devices(test::control_test_devices()) {
    devices.start(io.executor());
    EXPECT_TRUE(test::eventually([&] { return test::ready_for_control(devices); }));
    loop = std::make_unique<ControlLoop>(io.executor(), devices, p);
  }
  ~PersonRig() {
    loop.reset();
    devices.stop();
  }
  std::pair<double, double> wheels() {
    return devices.servo_simulator()->with([](hw::sim::ServoDevice& d) {
      return std::pair{d.state().wheel_speed(0, hw::MotorParams{}.left), d.state().wheel_speed(1, hw::MotorParams{}.right)};
    });
  }
  // Frames for `seconds`, the people posted before each; the last decision.
  nlohmann::json run(const LaserPersons& people, double seconds) {
    nlohmann::json last;
    for (int i = 0; i < static_cast<int>(seconds / 0.05); ++i) {
      loop->on_persons(people);
      last = loop->decide(no_faces(t += 0.05));
    }
    return last;
  }

  test::IoThread io;
  hw::Devices devices;
  std::unique_ptr<ControlLoop> loop;
  double t = 0.0;
};

TEST(ControlLoopPerson, DrivesTowardTheMastersPersonWithNoFaceInView) {
  PersonRig r;
  ASSERT_TRUE(test::eventually([&] {
    const auto j = r.run({master_at(5, 0.0, 2.8)}, 0.1);
    return j["state"] == "following" && r.wheels().first > 0.05;
  }));
  const auto j = r.loop->snapshot();
  EXPECT_EQ(j["target_person"]["id"], 5);
  EXPECT_EQ(j["target_track"], nullptr);
  EXPECT_NEAR(j["distance_cm"].get<double>(), 300.0, 5.0);  // the laser's range at its bearing
}

TEST(ControlLoopPerson, TurnsTowardTheMastersPersonBesideTheRobot) {
  PersonRig r;
  ASSERT_TRUE(test::eventually([&] {
    (void)r.run({master_at(5, 50.0, 1.0)}, 0.1);
    const auto [left, right] = r.wheels();
    return right - left > 0.02;  // counter-clockwise: toward the left
  }));
}

TEST(ControlLoopPerson, AMasterIdentityInDoubtHoldsTheRobot) {
  PersonRig r;
  const auto j = r.run({master_at(5, 0.0, 2.8, true)}, 1.0);
  EXPECT_NE(j["state"], "following");
  EXPECT_FALSE(j.contains("target_person"));
  EXPECT_EQ(j["reason"], "holding: the master's laser person is in doubt");
  EXPECT_NEAR(r.wheels().first, 0.0, 1e-6);
  // Followed, then in doubt: the robot stops rather than keep driving toward whoever it is now.
  ASSERT_TRUE(test::eventually([&] { return (void)r.run({master_at(5, 0.0, 2.8)}, 0.1), r.wheels().first > 0.05; }));
  EXPECT_NE(r.run({master_at(5, 0.0, 2.8, true)}, 2.0)["state"], "following");
  EXPECT_TRUE(test::eventually([&] { return (void)r.run({master_at(5, 0.0, 2.8, true)}, 0.1), std::abs(r.wheels().first) < 1e-6; }));
}

TEST(ControlLoopPerson, NobodyElseIsFollowedByLaser) {
  PersonRig r;
  const auto j = r.run({{2, 0.0, 2.8, std::nullopt, core::Role::stranger, false}, {3, 10.0, 2.0, 12, core::Role::known, false}}, 1.0);
  EXPECT_NE(j["state"], "following");
  EXPECT_NEAR(r.wheels().first, 0.0, 1e-6);
}

TEST(ControlLoopPerson, SwitchedOffTheRobotFollowsFacesOnly) {
  ControlParams p;
  p.follow_person = false;
  PersonRig r(p);
  const auto j = r.run({master_at(5, 0.0, 2.8)}, 1.0);
  EXPECT_NE(j["state"], "following");
  EXPECT_NEAR(r.wheels().first, 0.0, 1e-6);
}

TEST(ControlLoopPerson, SomebodyInTheWayStopsTheRobot) {
  PersonRig r;
  const LaserPerson master = master_at(5, 0.0, 2.8);
  ASSERT_TRUE(test::eventually([&] { return (void)r.run({master}, 0.1), r.wheels().first > 0.05; }));
  // A guest the laser tracks steps between the robot and the master: forward motion stops, and
  // the obstacle reported is the guest's body (the simulated scan sees only the wall at 3 m).
  const LaserPerson guest{8, 4.0, 0.45, std::nullopt, core::Role::stranger, false};
  EXPECT_TRUE(test::eventually([&] { return (void)r.run({master, guest}, 0.1), r.wheels().first < 1e-6; }));
  const auto j = r.run({master, guest}, 0.2);
  EXPECT_EQ(j["target_person"]["id"], 5);
  ASSERT_TRUE(j["obstacle"].is_object()) << j.dump();
  EXPECT_LT(j["obstacle"]["range_cm"].get<double>(), 35.0);
  EXPECT_LE(j["wheels"]["left"].get<double>(), 0.0);
  EXPECT_LE(j["wheels"]["right"].get<double>(), 0.0);
  // Gone again: the robot drives on toward the master.
  EXPECT_TRUE(test::eventually([&] { return (void)r.run({master}, 0.1), r.wheels().first > 0.05; }));
}

TEST(ControlLoopPerson, AGuestBesideThePathSlowsAndSteersAway) {
  PersonRig r;
  const LaserPerson master = master_at(5, 0.0, 2.8);
  ASSERT_TRUE(test::eventually([&] { return (void)r.run({master}, 0.1), r.wheels().first > 0.05; }));
  const auto free = r.run({master}, 0.5);
  const LaserPerson guest{8, 20.0, 0.85, std::nullopt, core::Role::stranger, false};  // ahead, on the left
  const auto slowed = r.run({master, guest}, 0.5);
  ASSERT_TRUE(slowed["obstacle"].is_object()) << slowed.dump();
  const double free_speed = free["wheels"]["left"].get<double>() + free["wheels"]["right"].get<double>();
  const double slowed_speed = slowed["wheels"]["left"].get<double>() + slowed["wheels"]["right"].get<double>();
  EXPECT_LT(slowed_speed, free_speed);
  EXPECT_GT(slowed["wheels"]["left"].get<double>(), slowed["wheels"]["right"].get<double>());  // turning right (CW)
}

TEST(ControlLoopPerson, ADesignatedPersonIsFollowedWhoeverItIsUntilItsTrackEnds) {
  ControlParams p;
  p.follow_person = false;  // a designation is followed without the master's person following
  PersonRig r(p);
  const LaserPerson stranger{7, 40.0, 1.5, std::nullopt, core::Role::stranger, false};
  r.loop->set_target_person(7);
  EXPECT_EQ(r.loop->target_person(), 7);
  ASSERT_TRUE(test::eventually([&] {
    const auto j = r.run({master_at(5, 0.0, 2.8), stranger}, 0.1);
    return j["state"] == "following" && j["target_person"]["id"] == 7 && r.wheels().second - r.wheels().first > 0.02;
  }));
  // The person's laser track ends: the designation with it, and the master's person is not
  // followed either (follow_person is off).
  auto j = r.run({master_at(5, 0.0, 2.8)}, 1.0);
  EXPECT_FALSE(j.contains("target_person")) << j.dump();
  EXPECT_FALSE(r.loop->target_person());
  j = r.run({master_at(5, 0.0, 2.8), stranger}, 1.0);
  EXPECT_FALSE(j.contains("target_person")) << "a person back under the same id is not designated again: " << j.dump();
  // A face track designated afterwards ends a person's designation.
  r.loop->set_target_person(7);
  EXPECT_TRUE(test::eventually([&] { return r.run({stranger}, 0.1)["target_person"]["id"] == 7; }));
  r.loop->set_target_track(3);
  EXPECT_FALSE(r.loop->target_person());
  EXPECT_FALSE(r.run({stranger}, 0.5).contains("target_person"));
}

}  // namespace
}  // namespace minder::server
