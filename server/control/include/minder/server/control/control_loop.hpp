// ControlLoop — the follow behaviour between perception and the robot's devices.
//
// Fed every processed frame (decide()), it picks the target
// (TargetPicker: a seen track whose identity is the master and whose evidence agrees, or the
// track designated with set_target_track(); with neither it moves only when `follow_nearest` is
// set; a master track not trusted on a frame holds the robot), runs the state machine and the
// configured controller (core/control), applies the obstacle logic (sonar sectors and the laser's
// view: its scan without the followed person's legs, and every other laser person's body; the
// more cautious decision wins, a stale scan blocks forward motion) and sends the commands
// through hw::Devices. While acquiring, the head centres the face whose identity is being voted.
// With no master face track to follow (none in view, or the master's only predicted), and
// `follow_person`, it follows the laser person carrying the master identity (on_persons(), the
// people tracker's latest scan): it steers by that person's bearing and keeps the distance by the
// laser. A master identity in doubt (on_persons says so, or two people carry it) is never
// followed: the robot holds as for a lost master. A laser person designated with
// set_target_person() is followed the same way, before any face.
//
// Modes: auto (the behaviour above), manual (only manual_ptz / manual_wheels move the robot),
// stopped (nothing moves). e_stop() works in every state: safe stop, mode stopped; its reason
// stays the `control` message's reason until the mode is changed.
//
// Safety: in auto mode a perception stall (no frame for `stall_timeout`), stale laser data, a
// lost motors/PTZ link or destruction stop the wheels and the PTZ. Manual wheel commands run for a
// bounded duration, kept alive by the loop's watchdog timer and stopped when it expires.
//
// Threading: the loop's state lives on a strand of the executor it is given; every frame, request
// and watchdog tick is a handler posted to that strand, so no two of them overlap and none of that
// state needs a lock. The devices are commanded only from the strand. What other threads read
// (snapshot, velocity_bound_mps) is an immutable value the strand publishes through an atomic
// shared_ptr; mode() and e_stops() are the requests' own view. Requests (set_mode, e_stop, manual_*,
// set_target_track) are checked on the caller's thread and posted in the order the mode went
// through them (one small mutex orders mode changes and their posts).
//
// Every public member may be called from any thread except the loop's strand. decide() and the
// destructor wait for the strand, so its executor must be running on another thread while they
// are called (minderd gives the loop a thread of its own: nothing else can hold up a stop). The
// destructor leaves the robot stopped and no handler touches the devices after it returns.
#pragma once

#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include <boost/asio/any_io_executor.hpp>
#include <nlohmann/json.hpp>

#include <minder/core/control/controller.hpp>
#include <minder/core/control/laser_obstacles.hpp>
#include <minder/core/control/obstacles.hpp>
#include <minder/core/control/state_machine.hpp>
#include <minder/core/control/velocity_bound.hpp>
#include <minder/core/types.hpp>
#include <minder/server/control/control_devices.hpp>
#include <minder/server/control/person_target.hpp>
#include <minder/server/control/target_picker.hpp>

namespace minder::hw {
class Devices;
}

namespace minder::server {

enum class ControlMode { automatic, manual, stopped };

inline constexpr std::string_view kPerceptionStall = "perception stall";

[[nodiscard]] const char* to_string(ControlMode m);                       // "auto" | "manual" | "stopped"
[[nodiscard]] std::optional<ControlMode> control_mode_from_string(std::string_view s);

struct ControlParams {
  core::control::ControllerParams controller{};
  core::control::ObstacleParams obstacles{};       // sonar and laser obstacles alike
  core::control::LaserObstacleParams laser_obstacles{};
  core::control::StateMachineParams states{};
  core::control::VelocityBoundParams velocity{};
  TargetPickerParams target{};                    // which track may be followed, which face looked at
  ControlMode mode = ControlMode::automatic;      // at start
  bool follow_nearest = false;                    // with no master: follow the largest face
  // With no master face track to follow (none in view, or only its prediction): follow the laser
  // person carrying the master identity, unless that identity is in doubt.
  bool follow_person = true;
  std::chrono::milliseconds stall_timeout{300};   // no processed frame for this long: stop
  std::chrono::milliseconds laser_stale{600};     // laser scan older than this: no driving
  std::chrono::milliseconds max_manual_duration{5000};
  std::chrono::milliseconds watchdog_period{50};
  double search_pan_dps = 12.0;                   // searching sweep / lost look-around speed
  double search_pan_limit_deg = 60.0;
  double search_tilt_deg = 12.0;                  // searching / lost: faces of people standing 1-2 m away
  double acquire_pan_dps = 30.0;                  // acquiring: head speed toward the face being judged
  double manual_max_pan_dps = 80.0, manual_max_tilt_dps = 50.0;

  bool operator==(const ControlParams&) const = default;
};

// An expected failure of a control request, for the API: status 400 / 409 / 422, with the field.
struct ControlError {
  int status = 422;
  std::string code;
  std::string message;
  std::optional<std::string> field;
};

using ControlResult = std::optional<ControlError>;  // nullopt = done

struct ManualPtz {
  std::optional<double> pan_speed, tilt_speed;  // °/s
  std::optional<double> pan_deg, tilt_deg;      // absolute
};

class ControlLoop {
 public:
  // The live robot (`devices` must outlive the loop), or any ControlDevices (recording, replay).
  // The loop runs on a strand of `executor`. `clock` is the time the stall, stale-laser and
  // manual-duration checks run on: real time, or a simulated robot's world clock (so a
  // faster-than-real-time run sees the same timeouts in its own time).
  ControlLoop(boost::asio::any_io_executor executor, hw::Devices& devices, ControlParams params,
              ControlClock clock = steady_now);
  ControlLoop(boost::asio::any_io_executor executor, std::shared_ptr<ControlDevices> devices, ControlParams params,
              ControlClock clock = steady_now);
  ~ControlLoop();
  ControlLoop(const ControlLoop&) = delete;
  ControlLoop& operator=(const ControlLoop&) = delete;

  // Posts the frame to the strand and waits until it is decided; returns the `control` message of
  // that decision (the same as snapshot() right after). One call per frame keeps a lockstep
  // driver (an evaluation, a replay) in step with the loop: nothing of this frame is left running.
  nlohmann::json decide(core::FrameResult frame);
  // What the watchdog does when frames stop coming: safe stop (reason kPerceptionStall) and a
  // controller reset. Public so a replay can apply a stall where the recorded run had one; posted,
  // so it lands before a decide() called after it from the same thread.
  void perception_stalled();

  // The WebSocket `control` message of the last decision.
  [[nodiscard]] nlohmann::json snapshot() const;
  // The multimodal paper's V = D_o·W_i/(D_i·ΔT) from the measured frame interval (nullopt
  // before two frames).
  [[nodiscard]] std::optional<double> velocity_bound_mps() const;
  [[nodiscard]] ControlMode mode() const;
  [[nodiscard]] std::uint64_t e_stops() const;

  void e_stop(const std::string& why = "e-stop");
  ControlResult set_mode(std::string_view mode);
  ControlResult manual_ptz(const ManualPtz& cmd);
  ControlResult manual_wheels(double left, double right, std::chrono::milliseconds duration);
  // The track to follow instead of the recognised master (PUT /api/v1/master); nullopt = master.
  // Ends a laser person's designation.
  void set_target_track(std::optional<int> track_id);
  // The laser person (on_persons' id) to follow instead of the recognised master, by its bearing
  // and range whether or not a face is seen, until its laser track ends; nullopt = master. Ends a
  // track's designation.
  void set_target_person(std::optional<int> laser_person_id);
  // The laser person designated with set_target_person() and followed until its laser track ends;
  // nullopt = none (the master, or a designated track, is followed).
  [[nodiscard]] std::optional<int> target_person() const;
  // The people of the latest tracked laser scan, with their identities (posted; returns at once).
  // They count for `laser_stale` on the loop's clock.
  void on_persons(LaserPersons persons);

 private:
  struct Impl;
  std::shared_ptr<Impl> impl_;  // shared with the handlers queued on the strand
};

}  // namespace minder::server
