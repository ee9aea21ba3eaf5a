// ControlDevices — what the control loop reads from and commands on the robot's devices, as plain
// values. The live implementation wraps hw::Devices; a recording decorator logs every answer per
// frame and a replay implementation gives the logged answers back, so a replayed control loop
// sees exactly what the recorded one saw (record/device_view.hpp).
//
// Thread-safety: the control loop calls them from its strand only, one call at a time; an
// implementation shared with other threads must be safe from any thread.
#pragma once

#include <minder/server/control/person_target.hpp>

#include <array>
#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <minder/core/control/laser_obstacles.hpp>
#include <minder/hardware/sonar.hpp>

namespace minder::hw {
class Devices;
}

namespace minder::server {

struct PanTilt {
  std::optional<double> pan_deg, tilt_deg;  // nullopt = not reported (or no PTZ)
};

using SonarNearest = std::array<std::optional<double>, hw::kSectorCount>;

// What the head and the wheels were last told (zero for a device that is not there).
struct DriveCommands {
  double pan_dps = 0, tilt_dps = 0;  // PTZ drive speeds
  double left = 0, right = 0;        // wheel targets, -1..1
};

class ControlDevices {
 public:
  virtual ~ControlDevices() = default;
  // "device lost: motors" / "device lost: ptz" when that configured link is not connected.
  [[nodiscard]] virtual std::optional<std::string> link_fault() = 0;
  [[nodiscard]] virtual PanTilt ptz_position() = 0;
  // Sets the laser's target bearing and returns the range there (nullopt: none or no laser).
  virtual std::optional<double> aim_laser(std::optional<double> bearing_deg) = 0;
  // True when a laser is configured and it has no scan, or none new for longer than `limit`.
  [[nodiscard]] virtual bool laser_stale(std::chrono::milliseconds limit) = 0;
  [[nodiscard]] virtual std::optional<SonarNearest> sonar_nearest() = 0;
  [[nodiscard]] virtual DriveCommands commanded() = 0;
  // The laser people the loop decides on this frame: `latest` (the newest scan's, nullopt when
  // none or stale) as given. Asked like a device so a recording stores the answer and a replay
  // gives it back (device_view.hpp); live devices pass it through.
  [[nodiscard]] virtual std::optional<LaserPersons> people_seen(std::optional<LaserPersons> latest) { return latest; }
  // The laser's obstacles on this frame: the latest scan's echoes without the `followed` person's
  // legs, `others`' bodies added (core::control::echo_sectors, with_bodies), and the scan's age on
  // the loop's clock (infinite before the first scan). nullopt when no laser is configured. Asked
  // as a whole so a recording stores the answer and a replay gives it back.
  [[nodiscard]] virtual std::optional<core::control::LaserObstacleView> laser_obstacles(
      const std::optional<core::control::PolarPoint>& /*followed*/, const std::vector<core::control::PolarPoint>& /*others*/,
      const core::control::LaserObstacleParams& /*params*/) {
    return std::nullopt;
  }

  virtual void safe_stop(const std::string& why) = 0;
  virtual void ptz_drive(double pan_dps, double tilt_dps) = 0;
  virtual void ptz_move_to(double pan_deg, double tilt_deg) = 0;
  virtual void set_wheels(double left, double right) = 0;
};

// The time the control loop's checks run on: real time or a simulated robot's world clock.
using ControlClock = std::function<std::chrono::steady_clock::time_point()>;

// Real time, the default ControlClock.
[[nodiscard]] inline std::chrono::steady_clock::time_point steady_now() { return std::chrono::steady_clock::now(); }

// The live robot. `devices` must outlive the result. `clock` judges the laser's staleness (by when
// its scan count last moved, so a simulated clock works as well as real time).
[[nodiscard]] std::shared_ptr<ControlDevices> control_devices(hw::Devices& devices, ControlClock clock = steady_now);

}  // namespace minder::server
