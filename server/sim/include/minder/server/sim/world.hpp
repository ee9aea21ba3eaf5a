// The simulated room the demo robot lives in: walls, furniture, a differential-drive robot
// (40 × 40 cm, camera at 1.3 m) and people walking along paths. Pure geometry and kinematics on a
// simulated clock: step() advances everything by dt; the range queries feed the laser and sonar
// simulators (through their world hooks) and the ground truth feeds the evaluation tool only.
//
// Frames: world x/y in metres, heading CCW from +x; bearings relative to the robot's heading,
// CCW positive, degrees (as the laser and sonar drivers). Not thread-safe: one owner (the hooks
// are called under the simulators' locks, so the owner serialises them with step()).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace minder::server::sim {

struct Pose {
  double x = 0.0, y = 0.0, heading_deg = 0.0;
};

struct Box {  // axis-aligned furniture, metres
  double x0, y0, x1, y1;
  double height = 0.75;
};

struct Waypoint {
  double x, y;
  double pause_s = 0.0;  // standing still on arrival
};

struct Person {
  std::string name;
  bool master = false;
  double height_m = 1.75;      // top of the head
  double speed_mps = 0.5;
  double radius_m = 0.2;
  double x = 0.0, y = 0.0, facing_deg = 180.0;
  std::vector<Waypoint> path;  // walked in order, then held at the last one (or again from the first)
  bool loop = false;
  bool watches_robot = false;  // looks back at the robot while walking (standing, everyone does)
  std::size_t next = 0;
  double paused_until = 0.0;
  double enter_s = 0.0;        // not in the room before this time
};

struct WorldParams {
  double width_m = 8.0, depth_m = 6.0;  // room: x in [0, depth], y in [-width/2, width/2]
  double robot_half_m = 0.2;            // 40 × 40 cm footprint
  double camera_height_m = 1.3;
  double full_scale_mps = 0.6;          // wheel speed 1.0 (the motors' calibration)
  double personal_space_m = 0.15;       // people wait rather than step closer to the robot's body
  double wheel_base_m = 0.34;
  std::vector<Box> furniture;
};

class World {
 public:
  explicit World(WorldParams p, Pose robot, std::vector<Person> people);

  // Advance by dt seconds with the wheels at (left, right) in full scale.
  void step(double dt, double left, double right);

  [[nodiscard]] double time() const { return t_; }
  [[nodiscard]] const Pose& robot() const { return robot_; }
  [[nodiscard]] const std::vector<Person>& people() const { return people_; }
  [[nodiscard]] const WorldParams& params() const { return params_; }
  [[nodiscard]] bool present(const Person& p) const { return t_ >= p.enter_s; }
  [[nodiscard]] std::size_t collisions() const { return collisions_; }  // contacts started

  // First hit along a ray at `bearing_deg`, metres from the robot's front edge (nullopt beyond max).
  [[nodiscard]] std::optional<double> range(double bearing_deg, double max_m = 5.6) const;
  // Distance between the robot's front and a person's body, metres.
  [[nodiscard]] double distance_to(const Person& p) const;
  // Bearing of a person from the robot, degrees CCW.
  [[nodiscard]] double bearing_to(const Person& p) const;

 private:
  void walk(Person& p, double dt);
  bool in_contact() const;

  WorldParams params_;
  Pose robot_;
  std::vector<Person> people_;
  double t_ = 0.0;
  bool touching_ = false;
  std::size_t collisions_ = 0;
};

}  // namespace minder::server::sim
