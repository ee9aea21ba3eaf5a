// SimRig — the simulated robot assembled, as `source.spec: "sim"` (the App) and `minder-eval
// follow` use it: the scenario's world and its clock; hw::Devices with every device on its "sim"
// driver (the byte-exact simulators behind ptys, clocked by the world, driven through the real
// serial drivers); the SimRobot tying simulators and world together; the head camera.
//
// Time: the world advances one frame period per camera frame. In the App the capture thread
// paces the frames, so the world runs in real time; the evaluation pulls frames as fast as
// perception allows (faster than real time) and calls settle() after each, so the drivers have
// seen the state of the step before perception and control run on it.
//
// Lifetime: create() builds and starts the devices on `executor` (which must be running on
// another thread: settle() and stop() wait for it). frame_source() keeps the rig alive.
// Thread-safety: frame_source()'s source is used by one thread; everything else any thread.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>

#include <boost/asio/any_io_executor.hpp>

#include <minder/core/source/frame_source.hpp>
#include <minder/hardware/devices.hpp>
#include <minder/hardware/sim/clock.hpp>
#include <minder/server/sim/sim_config.hpp>
#include <minder/server/sim/sim_frame_source.hpp>
#include <minder/server/sim/sim_robot.hpp>

namespace minder::server::sim {

inline constexpr const char* kSimSourceSpec = "sim";

class SimRig : public std::enable_shared_from_this<SimRig> {
 public:
  // Throws std::invalid_argument (scenario), std::runtime_error (no face photographs),
  // std::system_error (no pty).
  [[nodiscard]] static std::shared_ptr<SimRig> create(const SimConfig& config, const boost::asio::any_io_executor& executor);
  ~SimRig();
  SimRig(const SimRig&) = delete;
  SimRig& operator=(const SimRig&) = delete;

  [[nodiscard]] const std::shared_ptr<hw::Devices>& devices() const { return devices_; }
  [[nodiscard]] SimRobot& robot() { return *robot_; }
  [[nodiscard]] const SimFrameSource& camera() const { return *camera_; }
  [[nodiscard]] const SimConfig& config() const { return config_; }
  // The head camera as a FrameSource (each next() is one step of the world).
  [[nodiscard]] std::unique_ptr<core::FrameSource> frame_source();
  // The world clock as a steady_clock time point (a ControlClock for the control loop).
  [[nodiscard]] std::chrono::steady_clock::time_point now() const;
  // Waits (at most `bound`) until the simulators have run at the current world time and the
  // drivers hold what they report: the PTZ position, every laser scan sent, the wheel pulses.
  // Returns whether everything settled within the bound.
  bool settle(std::chrono::milliseconds bound = std::chrono::milliseconds(250));
  // Lockstep: every frame_source() step settles before the view is rendered (the evaluation);
  // off (the App), the world simply runs at the pace frames are pulled. Set before frames flow.
  void set_lockstep(bool on) { lockstep_ = on; }
  [[nodiscard]] std::size_t unsettled() const { return unsettled_; }  // settle() calls that timed out

 private:
  SimRig(const SimConfig& config, const boost::asio::any_io_executor& executor);

  SimConfig config_;
  std::shared_ptr<hw::sim::ManualClock> clock_ = std::make_shared<hw::sim::ManualClock>();  // shared with the devices
  std::chrono::steady_clock::time_point epoch_ = std::chrono::steady_clock::now();
  std::shared_ptr<hw::Devices> devices_;
  std::unique_ptr<SimRobot> robot_;
  std::unique_ptr<SimFrameSource> camera_;
  [[nodiscard]] std::optional<std::int64_t> laser_backlog() const;  // scans sent, not yet received
  std::int64_t min_laser_backlog_ = INT64_MAX;  // settle() only
  bool lockstep_ = false;
  std::atomic<std::size_t> unsettled_{0};
};

// Whether a source spec asks for the simulated robot.
[[nodiscard]] bool is_sim_source(const std::string& spec);

}  // namespace minder::server::sim
