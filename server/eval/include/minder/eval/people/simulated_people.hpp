// Simulated planar scans of people walking in a room, with exact ground truth, for the people
// tracker's tests and its CLEAR-MOT evaluation. Each person is two leg cylinders swinging with a
// walking gait (still when standing); walkers go between random waypoints and pause, two of them
// cross each other's path in front of the scanner; chairs (thin legs) and tables (thicker legs)
// stand in the room. Ranges carry Gaussian noise and random dropped echoes. A person is labelled
// on a scan when at least three echoes fall on its legs (the benchmarks' visibility rule).
// Deterministic for a given seed; scan() is const and thread-safe.
#pragma once

#include <minder/eval/people/clear_mot.hpp>
#include <minder/core/people/scan.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace minder::core::people {

struct SimulatedLaser {
  std::string name;
  double angle_min_deg = -90.0, angle_max_deg = 90.0, increment_deg = 0.5;
  double max_range_m = 8.0;
  double rate_hz = 5.0;
  double range_sd_m = 0.01;
};

// The configured scanners as the device simulators in hardware/ model them: the URG-04LX (SCIP
// 2.0, steps 44..725 of 1024 per turn, 5.6 m, 10 Hz) and the LMS200 (180 deg at 0.5 deg, 8 m, one
// scan per 200 ms).
[[nodiscard]] SimulatedLaser urg04lx();
[[nodiscard]] SimulatedLaser lms200();

struct Cylinder {
  Eigen::Vector2d centre{0.0, 0.0};  // sensor frame
  double radius = 0.0;
};

// Distance from the sensor to the nearest cylinder along the bearing; nullopt when none is hit.
[[nodiscard]] std::optional<double> range_to(const std::vector<Cylinder>& cylinders, double bearing_rad);

// One noiseless sweep of `laser` at time t_s over the cylinders alone (a beam that hits none
// has no echo), for tests that place legs and furniture by hand.
[[nodiscard]] PlanarScan render_cylinders(const SimulatedLaser& laser, const std::vector<Cylinder>& cylinders,
                                          double t_s);

struct PeopleSceneParams {
  std::uint64_t seed = 1;
  SimulatedLaser laser = urg04lx();
  double duration_s = 60.0;
  int walkers = 2;       // between random waypoints, besides the two crossers
  int chairs = 2;
  int tables = 1;
  double dropout = 0.01; // probability that a beam returns no echo
};

struct SimulatedScan {
  PlanarScan scan;
  std::vector<Labelled> people;  // visible people, sensor frame (the sensor stands still)
};

class SimulatedPeopleScene {
 public:
  explicit SimulatedPeopleScene(PeopleSceneParams params);
  [[nodiscard]] int scans() const { return static_cast<int>(frames_.size()); }
  [[nodiscard]] SimulatedScan scan(int k) const;

  struct Circle {
    Cylinder shape;
    int person = -1;  // -1 = furniture
  };

 private:
  PeopleSceneParams params_;
  std::vector<Circle> furniture_;
  std::vector<std::vector<Circle>> frames_;  // per scan, every person's two legs
  int people_ = 0;
};

}  // namespace minder::core::people
