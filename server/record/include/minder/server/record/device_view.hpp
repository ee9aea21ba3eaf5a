// The control loop's view of the devices, per frame, recorded and replayed. Serial bytes alone do
// not make a replay deterministic (what a driver has parsed by a given frame depends on thread
// timing), so a recording also stores, with each frame, every answer the control loop got from
// ControlDevices in call order:
//
//   {"fault":[str|null…], "ptz":[[pan|null, tilt|null]…], "laser":[m|null…], "stale":[bool…],
//    "sonar":[[m|null ×32]|null…], "commanded":[[pan_dps, tilt_dps, left, right]…], "safe_stop":[reason…],
//    "people":[[{"id","bearing_deg","range_m","person_id"|null,"role","in_doubt"}…]|null…],
//    "laser_obstacles":[{"sectors":[m|null ×32], "age_s":s|null}|null…]}
//
// A frame without "laser_obstacles" (a loop that did not ask) replays as "the laser tells nothing
// about obstacles", not as a divergence.
//
// `safe_stop` also logs the stops the control loop's watchdog made since the previous frame (a
// perception stall), which a replay applies before the frame (ControlLoop::perception_stalled).
//
// RecordingDeviceView wraps the live ControlDevices and collects those answers; take_frame()
// returns and clears them. ReplayDeviceView answers from one frame's object at a time (set_frame)
// and counts `divergences`: questions the recorded loop never asked on that frame (the replayed
// control took another path), answered as "nothing known". Commands to a replay view go nowhere.
//
// Thread-safety: both are safe from any thread (one mutex each).
#pragma once

#include <map>
#include <memory>
#include <mutex>

#include <nlohmann/json.hpp>

#include <minder/server/control/control_devices.hpp>

namespace minder::server {

class RecordingDeviceView final : public ControlDevices {
 public:
  explicit RecordingDeviceView(std::shared_ptr<ControlDevices> live) : live_(std::move(live)) {}
  [[nodiscard]] nlohmann::json take_frame();

  std::optional<std::string> link_fault() override;
  PanTilt ptz_position() override;
  std::optional<double> aim_laser(std::optional<double> bearing_deg) override;
  bool laser_stale(std::chrono::milliseconds limit) override;
  std::optional<SonarNearest> sonar_nearest() override;
  DriveCommands commanded() override;
  std::optional<LaserPersons> people_seen(std::optional<LaserPersons> latest) override;
  std::optional<core::control::LaserObstacleView> laser_obstacles(const std::optional<core::control::PolarPoint>& followed,
                                                                  const std::vector<core::control::PolarPoint>& others,
                                                                  const core::control::LaserObstacleParams& p) override;
  void safe_stop(const std::string& why) override;
  void ptz_drive(double pan_dps, double tilt_dps) override { live_->ptz_drive(pan_dps, tilt_dps); }
  void ptz_move_to(double pan_deg, double tilt_deg) override { live_->ptz_move_to(pan_deg, tilt_deg); }
  void set_wheels(double left, double right) override { live_->set_wheels(left, right); }

 private:
  void note(const char* key, nlohmann::json value);
  std::shared_ptr<ControlDevices> live_;
  std::mutex mu_;
  nlohmann::json frame_ = nlohmann::json::object();
};

class ReplayDeviceView final : public ControlDevices {
 public:
  void set_frame(const nlohmann::json& view);
  [[nodiscard]] std::uint64_t divergences() const;
  // Perception stalls the recorded run had before this frame.
  [[nodiscard]] std::size_t stalls() const;

  std::optional<std::string> link_fault() override;
  PanTilt ptz_position() override;
  std::optional<double> aim_laser(std::optional<double> bearing_deg) override;
  bool laser_stale(std::chrono::milliseconds limit) override;
  std::optional<SonarNearest> sonar_nearest() override;
  DriveCommands commanded() override;
  std::optional<LaserPersons> people_seen(std::optional<LaserPersons> latest) override;
  std::optional<core::control::LaserObstacleView> laser_obstacles(const std::optional<core::control::PolarPoint>& followed,
                                                                  const std::vector<core::control::PolarPoint>& others,
                                                                  const core::control::LaserObstacleParams& p) override;
  void safe_stop(const std::string&) override {}
  void ptz_drive(double, double) override {}
  void ptz_move_to(double, double) override {}
  void set_wheels(double, double) override {}

 private:
  [[nodiscard]] std::optional<nlohmann::json> next(const char* key);
  mutable std::mutex mu_;
  nlohmann::json frame_ = nlohmann::json::object();
  std::map<std::string, std::size_t> used_;
  std::uint64_t divergences_ = 0;
};

}  // namespace minder::server
