// Robot — minderd's device links and the control loop that drives them.
//
// start() builds the device set of the "devices" section (or takes the simulated robot's) and a
// control loop over it; restart_control() replaces the loop alone, over the same links. The old
// set is stopped first — wheels stopped, PTZ halted, ports closed — so two drivers never share a
// port. A recording wraps every port and every answer the loop gets; a replay plays the recorded
// links instead of the configured ports.
//
// Thread-safety: start(), restart_control() and the stops are called one at a time (minderd runs
// them on one strand, or before any other thread starts); every other member may be called from
// any thread and sees the current set (the holders are atomic). The control loop's strand runs on
// a thread of its own, so no perception, enrolment or request can hold up a stop.
#pragma once

#include <minder/common/shared_holder.hpp>
#include <minder/hardware/devices.hpp>
#include <minder/hardware/record/replay_byte_port.hpp>
#include <minder/server/config/config.hpp>
#include <minder/server/control/control_loop.hpp>

#include <boost/asio/any_io_executor.hpp>
#include <boost/asio/thread_pool.hpp>

#include <nlohmann/json.hpp>

#include <atomic>
#include <memory>
#include <optional>
#include <vector>

namespace minder::server {

class SessionRecorder;
struct Recording;

namespace sim {
class SimRig;
}

class Robot {
 public:
  struct Options {
    boost::asio::any_io_executor io;             // the device links run here
    SessionRecorder* recorder = nullptr;         // --record: must outlive the Robot
    std::shared_ptr<const Recording> replay;     // --replay: the recorded links replace the ports
    hw::ReplayPacing replay_pacing = hw::ReplayPacing::recorded;
  };

  explicit Robot(Options options);
  ~Robot();
  Robot(const Robot&) = delete;
  Robot& operator=(const Robot&) = delete;

  // The simulated robot (source "sim"), set once before the first start(): its devices are the
  // rig's for the Robot's lifetime ("devices" is not read), and control runs on the world's clock.
  void use_sim_rig(std::shared_ptr<sim::SimRig> rig);

  // Replaces the device set and its control loop (at start and when "devices" changes). No
  // device configured: no set, no loop. Throws what hw::Devices throws for a bad set.
  void start(const Config& c);
  // Replaces the control loop (when "control" changes), over the current device set.
  void restart_control(const Config& c);
  // Safety first at shutdown: the control loop goes (safe stop), then the device links.
  void stop_control();
  void stop_devices();

  [[nodiscard]] std::shared_ptr<ControlLoop> control_loop() const;  // null while there is none
  [[nodiscard]] std::shared_ptr<hw::Devices> devices() const;       // null while there is none
  [[nodiscard]] std::vector<hw::LinkState> link_states() const;

  // The control loop's decision on a frame (its `control` message); null without a loop.
  nlohmann::json decide(const core::FrameResult& result);
  void set_target_track(std::optional<int> track_id);
  void set_target_person(std::optional<int> laser_person_id);
  // The laser person designated so and still followed (ControlLoop::target_person); none without control.
  [[nodiscard]] std::optional<int> target_person() const;
  // The multimodal paper's fastest followable speed from the measured frame interval (null
  // without control).
  [[nodiscard]] nlohmann::json velocity_bound() const;

 private:
  struct Control;

  void start_control(std::shared_ptr<hw::Devices> devices, const ControlParams& params);

  Options options_;
  std::shared_ptr<sim::SimRig> sim_rig_;
  std::atomic<bool> drives_{false};  // the current set has a PTZ or motors for a loop to drive
  common::SharedHolder<hw::Devices> devices_;
  // Declared before control_, so it outlives every loop.
  boost::asio::thread_pool control_thread_{1};
  common::SharedHolder<Control> control_;
};

}  // namespace minder::server
