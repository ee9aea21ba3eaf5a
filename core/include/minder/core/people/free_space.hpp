// Free-space evidence for people tracking: the recent scans, each with the sensor's pose in the
// fixed (odometry) frame, so that a leg candidate can be asked whether the laser saw through its
// place earlier. Something standing now where beams passed before has moved in; a static object
// (pillar, chair leg, bin, door frame) blocks every beam aimed at its place from any viewpoint, so
// it is never seen through. A person who walks in and stops is thereby told from clutter without
// having to travel; one standing since before the laser first looked there carries no evidence.
//
// A place counts as seen through by a remembered scan only when every beam of that scan within
// `lateral_m` of the place reached more than `margin_m` beyond it: a beam passing beside a thin
// object, a pose error of a few centimetres, or a mixed echo at an object's edge is not enough.
// Beams stopped short (occluded), outside the field of view or without an echo give no evidence:
// a dark or glossy object returns no echo at longer ranges, so "no echo" is not "free".
//
// Not thread-safe; deterministic. Memory: one scan's ranges every `keep_every_s` over `memory_s`.
#pragma once

#include <minder/core/people/scan.hpp>

#include <Eigen/Core>

#include <deque>
#include <vector>

namespace minder::core::people {

struct FreeSpaceParams {
  // How far back scans are remembered: longer finds the free space of a person who arrived
  // while tracked poorly, at the price of more odometry drift between then and now.
  double memory_s = 10.0;
  double keep_every_s = 0.2;  // spacing of the remembered scans (consecutive ones see nearly the same)
  // Beams must reach this far beyond the place: more than a standing person's sway and the
  // depth of a leg's axis behind its surface, so a static object never passes on range noise.
  double margin_m = 0.10;
  // Every beam within this lateral distance of the place must pass: wider than half a leg-wide
  // object plus the lateral pose error at range, so a beam slipping past a thin static object
  // does not count.
  double lateral_m = 0.15;
};

class FreeSpaceMemory {
 public:
  explicit FreeSpaceMemory(FreeSpaceParams params = {});

  // Remembers `scan` taken at `sensor` (fixed frame) if the last remembered one is at least
  // keep_every_s older; forgets scans older than memory_s. Scans come in time order.
  void add(const PlanarScan& scan, const Pose2& sensor);

  // How many remembered scans saw through `place` (fixed frame).
  [[nodiscard]] int seen_through(const Eigen::Vector2d& place) const;

  [[nodiscard]] std::size_t remembered() const { return scans_.size(); }

 private:
  struct Remembered {
    double t_s = 0.0;
    Pose2 sensor;
    double angle_min_rad = 0.0, angle_increment_rad = 0.0;
    std::vector<float> ranges_m;  // <= 0 = no echo
  };
  [[nodiscard]] bool passes(const Remembered& r, const Eigen::Vector2d& place) const;

  FreeSpaceParams params_;
  std::deque<Remembered> scans_;
};

}  // namespace minder::core::people
