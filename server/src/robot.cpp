#include "robot.hpp"

#include <minder/server/control/control_devices.hpp>
#include <minder/server/log.hpp>
#include <minder/server/record/session_recorder.hpp>
#include <minder/server/replay/replay_inputs.hpp>
#include <minder/server/sim/sim_rig.hpp>

#include <chrono>

namespace minder::server {

using nlohmann::json;

// The control loop with the device set it drives: the loop is declared last, so it is destroyed
// (and safe-stops) before its devices go.
struct Robot::Control {
  Control(boost::asio::any_io_executor ex, std::shared_ptr<hw::Devices> d, const ControlParams& p, ControlClock clock,
          SessionRecorder* recorder)
      : devices(std::move(d)),
        loop(std::move(ex), recorder ? recorder->wrap(control_devices(*devices, clock)) : control_devices(*devices, clock), p,
             clock) {}
  std::shared_ptr<hw::Devices> devices;
  ControlLoop loop;
};

Robot::Robot(Options options) : options_(std::move(options)) {}

Robot::~Robot() = default;

void Robot::use_sim_rig(std::shared_ptr<sim::SimRig> rig) { sim_rig_ = std::move(rig); }

void Robot::start(const Config& c) {
  control_.store(nullptr);
  if (auto old = devices_.exchange(nullptr); old && !sim_rig_) old->stop();
  std::shared_ptr<hw::Devices> d;
  bool drives = true;
  if (sim_rig_) {
    // The simulated robot's devices live as long as the rig; the "devices" section is ignored.
    d = sim_rig_->devices();
  } else {
    auto cfg = c.devices;
    if (!cfg.ptz && !cfg.laser && !cfg.motors && !cfg.sonar) {
      drives_ = false;
      return;
    }
    hw::DeviceHooks hooks;
    if (options_.recorder) hooks.port_hook = options_.recorder->port_hook();
    if (options_.replay)
      use_recorded_links(cfg, hooks, *options_.replay, options_.replay_pacing, std::chrono::steady_clock::now());
    drives = cfg.ptz || cfg.motors;
    d = std::make_shared<hw::Devices>(std::move(cfg), std::move(hooks));
    d->start(options_.io);
  }
  devices_.store(d);
  drives_ = drives;
  if (drives) start_control(d, c.control);
  MINDER_LOG(info, "devices") << "started " << d->names().size() << " device link(s)";
}

void Robot::restart_control(const Config& c) {
  control_.store(nullptr);
  if (auto d = devices_.load(); d && drives_) start_control(std::move(d), c.control);
}

void Robot::start_control(std::shared_ptr<hw::Devices> devices, const ControlParams& params) {
  ControlClock clock = steady_now;
  if (sim_rig_) clock = [rig = sim_rig_] { return rig->now(); };
  control_.store(std::make_shared<Control>(control_thread_.get_executor(), std::move(devices), params, std::move(clock),
                                           options_.recorder));
}

void Robot::stop_control() { control_.store(nullptr); }

void Robot::stop_devices() {
  if (auto d = devices_.exchange(nullptr)) d->stop();
}

std::shared_ptr<ControlLoop> Robot::control_loop() const {
  auto c = control_.load();
  return c ? std::shared_ptr<ControlLoop>(c, &c->loop) : nullptr;
}

std::shared_ptr<hw::Devices> Robot::devices() const { return devices_.load(); }

std::vector<hw::LinkState> Robot::link_states() const {
  const auto d = devices_.load();
  return d ? d->link_states() : std::vector<hw::LinkState>{};
}

json Robot::decide(const core::FrameResult& result) {
  const auto c = control_.load();
  return c ? c->loop.decide(result) : json(nullptr);
}

void Robot::set_target_track(std::optional<int> track_id) {
  if (auto c = control_.load()) c->loop.set_target_track(track_id);
}

void Robot::set_target_person(std::optional<int> laser_person_id) {
  if (auto c = control_.load()) c->loop.set_target_person(laser_person_id);
}

std::optional<int> Robot::target_person() const {
  const auto c = control_.load();
  return c ? c->loop.target_person() : std::nullopt;
}

json Robot::velocity_bound() const {
  const auto c = control_.load();
  const auto v = c ? c->loop.velocity_bound_mps() : std::nullopt;
  return v ? json(*v) : json(nullptr);
}

}  // namespace minder::server
