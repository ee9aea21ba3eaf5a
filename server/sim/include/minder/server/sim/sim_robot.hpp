// SimRobot — the simulated world connected to hw::Devices' "sim" drivers: the laser (SCIP2) and
// sonar (rFLEX) simulators answer from the world through their range hooks, the wheel speeds are
// read back from the servo simulator's pulses and the head's pan/tilt from the VISCA simulator, so
// the robot moves exactly as the serial commands told it to.
//
// Thread-safety: step(), the getters and the hooks (called on the simulators' host threads) are
// serialised by an internal mutex; step() never holds it while taking a simulator's lock.
#pragma once

#include <mutex>
#include <optional>

#include <minder/hardware/sim/clock.hpp>
#include <minder/server/sim/world.hpp>

namespace minder::hw {
class Devices;
}

namespace minder::server::sim {

struct HeadPose {
  double pan_deg = 0.0, tilt_deg = 0.0;
};

// Where a point of the world appears in the camera: pixel coordinates in a `width`×`height`
// image of horizontal field of view `hfov_deg` (square pixels).
struct CameraModel {
  int width = 320, height = 240;
  double hfov_deg = 48.8;

  bool operator==(const CameraModel&) const = default;
};

struct Projection {
  double u = 0.0, v = 0.0;  // pixels
  double depth_m = 0.0;     // along the optical axis
  double pixels_per_m = 0.0;  // at that depth
  [[nodiscard]] bool inside(const CameraModel& c) const { return u >= 0 && u < c.width && v >= 0 && v < c.height; }
};

// Projection of a world point (x, y, height z) through the head camera of `world`'s robot with
// the head at `head`; nullopt when behind the camera, pixel coordinates may lie outside the image.
[[nodiscard]] std::optional<Projection> project(const World& world, const HeadPose& head, double x, double y, double z,
                                                const CameraModel& cam);

class SimRobot {
 public:
  // `devices` must have ptz, laser (sim_protocol scip2), motors and sonar on driver "sim".
  // Installs the range hooks; the devices must outlive this object's use of them. A `clock`
  // (the devices' clock, hw::DeviceHooks::clock) is advanced by every step(), so the devices live in world time.
  SimRobot(World world, hw::Devices& devices, hw::sim::ManualClock* clock = nullptr);
  ~SimRobot();  // removes the hooks
  SimRobot(const SimRobot&) = delete;
  SimRobot& operator=(const SimRobot&) = delete;

  // Advance the world by dt with the wheel speeds the servo simulator is producing.
  void step(double dt);
  // Re-reads the head's pan/tilt from the VISCA simulator (after it has moved to the world's time).
  void sync_head();

  [[nodiscard]] World world() const;      // a copy (ground truth)
  [[nodiscard]] HeadPose head() const;    // as of the last step()
  [[nodiscard]] double wheel_left() const;
  [[nodiscard]] double wheel_right() const;

  // project() above with the world and head of the last step.
  [[nodiscard]] std::optional<Projection> project(double x, double y, double z, const CameraModel& cam) const;

 private:
  hw::Devices& devices_;
  hw::sim::ManualClock* clock_;
  mutable std::mutex mu_;
  World world_;
  HeadPose head_;
  double left_ = 0.0, right_ = 0.0;
};

}  // namespace minder::server::sim
