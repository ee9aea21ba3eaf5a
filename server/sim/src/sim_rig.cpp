#include <minder/server/sim/sim_rig.hpp>

#include <cmath>
#include <thread>

#include <minder/hardware/sim/laser_devices.hpp>
#include <minder/hardware/sim/servo_device.hpp>
#include <minder/hardware/sim/visca_device.hpp>
#include <minder/server/sim/scenarios.hpp>

namespace minder::server::sim {
namespace {

using namespace std::chrono_literals;

hw::DevicesConfig rig_devices() {
  hw::DevicesConfig c;
  c.ptz = hw::PtzConfig{};
  c.ptz->driver = "sim";
  // Position polled often: the pan the controller reads is the one the camera rendered with.
  c.ptz->visca.poll_period = 10ms;
  c.laser = hw::LaserConfig{};
  c.laser->driver = "sim";
  c.motors = hw::MotorsConfig{};
  c.motors->driver = "sim";
  // The default controller limits its accelerations itself (control.pd max_*_accel), so the
  // driver adds no ramp. Pulses go out every 5 ms, so a command reaches the simulator within one
  // settle().
  c.motors->motors.max_acceleration = 0.0;
  c.motors->motors.frame_period = 5ms;
  c.sonar = hw::SonarConfig{};
  c.sonar->driver = "sim";
  return c;
}

// A FrameSource that keeps its rig alive.
class RigSource final : public core::FrameSource {
 public:
  RigSource(std::shared_ptr<SimRig> rig, core::FrameSource& camera) : rig_(std::move(rig)), camera_(camera) {}
  [[nodiscard]] std::optional<core::Frame> next() override { return camera_.next(); }
  [[nodiscard]] double fps() const override { return camera_.fps(); }
  [[nodiscard]] bool live() const override { return camera_.live(); }
  [[nodiscard]] std::string description() const override {
    return "sim: " + rig_->config().scenario + " scenario, seed " + std::to_string(rig_->config().seed);
  }

 private:
  std::shared_ptr<SimRig> rig_;
  core::FrameSource& camera_;
};

}  // namespace

bool is_sim_source(const std::string& spec) { return spec == kSimSourceSpec; }

std::shared_ptr<SimRig> SimRig::create(const SimConfig& config, const boost::asio::any_io_executor& executor) {
  return std::shared_ptr<SimRig>(new SimRig(config, executor));
}

SimRig::SimRig(const SimConfig& config, const boost::asio::any_io_executor& executor) : config_(config) {
  World world = make_scenario(config_.scenario, config_.seed);
  // The devices live in world time, the motors' command watchdog among them: one command per
  // simulated frame is healthy however slowly a loaded host renders and perceives.
  devices_ = std::make_shared<hw::Devices>(rig_devices(), hw::DeviceHooks{{}, [clock = clock_] { return clock->now(); }});
  devices_->start(executor);
  robot_ = std::make_unique<SimRobot>(std::move(world), *devices_, clock_.get());
  camera_ = std::make_unique<SimFrameSource>(*robot_, config_.camera, [this] {
    if (lockstep_) settle();
    robot_->sync_head();  // the camera renders the head where the simulator has it now
  });
}

SimRig::~SimRig() {
  camera_.reset();
  robot_.reset();  // the range hooks go before the devices
  devices_->stop();
}

std::unique_ptr<core::FrameSource> SimRig::frame_source() {
  return std::make_unique<RigSource>(shared_from_this(), *camera_);
}

std::chrono::steady_clock::time_point SimRig::now() const {
  return epoch_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(clock_->now());
}

std::optional<std::int64_t> SimRig::laser_backlog() const {
  const auto laser = devices_->laser();
  if (!laser) return std::nullopt;
  const auto sent = devices_->scip2_simulator()->with([](hw::sim::Scip2Device& d) { return d.state().scans_sent; });
  return static_cast<std::int64_t>(sent) - static_cast<std::int64_t>(laser->scans);
}

bool SimRig::settle(std::chrono::milliseconds bound) {
  const auto end = std::chrono::steady_clock::now() + bound;
  // One host tick and one motor frame: every simulator has advanced to the world's time and the
  // motor driver has sent the newest command.
  std::this_thread::sleep_for(hw::sim::SimHostParams{}.tick + 1ms);
  const auto settled = [&] {
    const auto ptz = devices_->ptz();
    const auto head = devices_->ptz_simulator()->with([](hw::sim::ViscaDevice& d) { return d.state(); });
    if (!ptz || !ptz->pan_deg || !ptz->tilt_deg || std::abs(*ptz->pan_deg - head.pan_deg) > 0.2 ||
        std::abs(*ptz->tilt_deg - head.tilt_deg) > 0.2)
      return false;
    // A scan can be lost to the driver's handshake; the smallest backlog seen is the steady one.
    const auto backlog = laser_backlog();
    if (!backlog) return false;
    min_laser_backlog_ = std::min(min_laser_backlog_, *backlog);
    if (*backlog > min_laser_backlog_) return false;
    const auto wheels = devices_->wheels();
    const hw::MotorParams cal{};
    const auto pulses = devices_->servo_simulator()->with([&](hw::sim::ServoDevice& d) {
      return std::make_pair(d.state().channels[cal.left_channel].pulse_us, d.state().channels[cal.right_channel].pulse_us);
    });
    return wheels && pulses.first && pulses.second && std::abs(*pulses.first - wheels->left_pulse_us) < 1.0 &&
           std::abs(*pulses.second - wheels->right_pulse_us) < 1.0;
  };
  while (!settled()) {
    if (std::chrono::steady_clock::now() > end) {
      ++unsettled_;
      // A scan lost later (a slow host) raises the steady backlog for good: it is the new one,
      // or every later settle() would wait out its bound.
      if (const auto backlog = laser_backlog()) min_laser_backlog_ = *backlog;
      return false;
    }
    std::this_thread::sleep_for(1ms);
  }
  return true;
}

}  // namespace minder::server::sim
