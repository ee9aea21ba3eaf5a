// The simulated room the demo robot lives in: walls, furniture, a differential-drive robot
// (40 × 40 cm, camera at 1.3 m) and people walking along paths. Pure geometry and kinematics on a
// simulated clock: step() advances everything by dt; the range queries feed the laser and sonar
// simulators (through their world hooks) and the ground truth feeds the evaluation tool only.
//
// People give the robot room (WorldParams::personal_space_m): a walker whose way passes the robot
// steps round it, a standing person it comes too close to steps back, and a waypoint the robot
// stands on counts as reached where the walker stops short of it. Walkers pass one another the same
// way, closer (WorldParams::passing_m).
//
// People are a body circle (radius_m) to the sonars, the camera's occlusion and contacts, and two
// leg cylinders to the laser, which sweeps at shin height: side by side across the walking
// direction, swinging alternately along it while the person walks, together once they stand.
//
// Frames: world x/y in metres, heading CCW from +x; bearings relative to the robot's heading,
// CCW positive, degrees (as the laser and sonar drivers). Not thread-safe: one owner (the hooks
// are called under the simulators' locks, so the owner serialises them with step()).
#pragma once

#include <array>
#include <limits>
#include <optional>
#include <string>
#include <utility>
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
  bool watches_robot = false;  // looks back at the robot while walking (standing, see below)
  std::size_t next = 0;
  double paused_until = 0.0;
  double enter_s = 0.0;        // not in the room before this time
  // Standing, a person turns to face the robot until this time, and keeps facing where they
  // walked afterwards (a master who walks away and never looks back).
  double faces_robot_until_s = std::numeric_limits<double>::infinity();
  // Gait (World::step keeps them): walking direction, phase of the stride, swing 0 (standing,
  // legs together) .. 1 (walking).
  double walk_deg = 180.0, gait_phase = 0.0, swing = 0.0;
};

struct LegCircle {
  double x, y, radius;
};

inline constexpr double kLegRadiusM = 0.06;
inline constexpr double kLegSpreadM = 0.25;   // centre to centre, across the walking direction
inline constexpr double kLegSwingM = 0.15;    // each leg's furthest reach along it while walking
inline constexpr double kStrideM = 1.2;       // metres walked per gait cycle

// The two leg cylinders of a person as the laser sees them now.
[[nodiscard]] std::array<LegCircle, 2> legs_of(const Person& p);

struct WorldParams {
  double width_m = 8.0, depth_m = 6.0;  // room: x in [0, depth], y in [-width/2, width/2]
  double robot_half_m = 0.2;            // 40 × 40 cm footprint
  double camera_height_m = 1.3;
  double full_scale_mps = 0.6;          // wheel speed 1.0 (the motors' calibration)
  // People keep this far from the robot's body: walking, they step round it; standing, they step
  // back out of its way when it comes closer (as people do with a robot).
  double personal_space_m = 0.4;
  double passing_m = 0.1;               // between two people's bodies, when one walks past the other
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

  // First hit along a ray at `bearing_deg`, metres from the robot's front edge (nullopt beyond max):
  // people are body circles (the sonars' wide beams), or their legs (the laser).
  enum class Sees { bodies, legs };
  [[nodiscard]] std::optional<double> range(double bearing_deg, double max_m = 5.6, Sees sees = Sees::bodies) const;
  // Distance between the robot's front and a person's body, metres.
  [[nodiscard]] double distance_to(const Person& p) const;
  // Bearing of a person from the robot, degrees CCW.
  [[nodiscard]] double bearing_to(const Person& p) const;

 private:
  void walk(Person& p, double dt);       // along the path, then the gait
  void walk_path(Person& p, double dt);
  void stride(Person& p, double walked_m, double dt) const;
  bool step_clear(Person& p, double toward_deg, double step_m, bool on_path);
  [[nodiscard]] std::optional<std::pair<double, double>> in_the_way(const Person& p, double x, double y,
                                                                  bool absolute) const;
  [[nodiscard]] double robot_gap(const Person& p, double x, double y) const;
  [[nodiscard]] bool walkable(const Person& p, double x, double y) const;
  bool in_contact() const;

  WorldParams params_;
  Pose robot_;
  std::vector<Person> people_;
  double t_ = 0.0;
  bool touching_ = false;
  std::size_t collisions_ = 0;
};

}  // namespace minder::server::sim
