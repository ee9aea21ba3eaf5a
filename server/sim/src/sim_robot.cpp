#include <minder/server/sim/sim_robot.hpp>

#include <cmath>
#include <numbers>

#include <minder/hardware/devices.hpp>
#include <minder/hardware/sim/laser_devices.hpp>
#include <minder/hardware/sim/rflex_device.hpp>
#include <minder/hardware/sim/servo_device.hpp>
#include <minder/hardware/sim/visca_device.hpp>

namespace minder::server::sim {
namespace {

constexpr double kRad = std::numbers::pi / 180.0;

}  // namespace

SimRobot::SimRobot(World world, hw::Devices& devices, hw::sim::ManualClock* clock)
    : devices_(devices), clock_(clock), world_(std::move(world)) {
  if (auto* laser = devices_.scip2_simulator())
    laser->with([this](hw::sim::Scip2Device& d) {
      d.set_range_hook([this](double bearing) {
        std::lock_guard lock(mu_);
        return world_.range(bearing, 5.6, World::Sees::legs);  // the URG-04LX's reach, at shin height
      });
    });
  if (auto* sonar = devices_.rflex_simulator())
    sonar->with([this](hw::sim::RflexDevice& d) {
      const hw::SonarGeometry g{};
      d.set_range_hook([this, g](unsigned i) {
        std::lock_guard lock(mu_);
        return world_.range(g.first_bearing_deg + g.spacing_deg * i, g.max_range_m);
      });
    });
}

SimRobot::~SimRobot() {
  if (auto* laser = devices_.scip2_simulator())
    laser->with([](hw::sim::Scip2Device& d) { d.set_range_hook(hw::sim::wall_at(3.0)); });
  if (auto* sonar = devices_.rflex_simulator())
    sonar->with([](hw::sim::RflexDevice& d) { d.set_range_hook([](unsigned) { return std::optional<double>(); }); });
}

namespace {

HeadPose head_of(hw::Devices& devices) {
  HeadPose head;
  if (auto* ptz = devices.ptz_simulator())
    ptz->with([&](hw::sim::ViscaDevice& d) {
      const auto s = d.state();
      head = {s.pan_deg, s.tilt_deg};
    });
  return head;
}

}  // namespace

void SimRobot::sync_head() {
  const HeadPose head = head_of(devices_);  // the simulator's lock before ours, as in step()
  std::lock_guard lock(mu_);
  head_ = head;
}

void SimRobot::step(double dt) {
  // Simulator locks first, then ours: the hooks take ours while the host holds its own.
  const hw::MotorParams cal{};
  double left = 0.0, right = 0.0;
  if (auto* servo = devices_.servo_simulator())
    servo->with([&](hw::sim::ServoDevice& d) {
      left = d.state().wheel_speed(cal.left_channel, cal.left);
      right = d.state().wheel_speed(cal.right_channel, cal.right);
    });
  const HeadPose head = head_of(devices_);
  std::lock_guard lock(mu_);
  left_ = left, right_ = right, head_ = head;
  world_.step(dt, left, right);
  // The devices' time follows the world's (rounded to whole nanoseconds from the world's sum).
  if (clock_) clock_->advance(hw::sim::SimTime(static_cast<hw::sim::SimTime::rep>(world_.time() * 1e9)) - clock_->now());
}

World SimRobot::world() const {
  std::lock_guard lock(mu_);
  return world_;
}

HeadPose SimRobot::head() const {
  std::lock_guard lock(mu_);
  return head_;
}

double SimRobot::wheel_left() const {
  std::lock_guard lock(mu_);
  return left_;
}

double SimRobot::wheel_right() const {
  std::lock_guard lock(mu_);
  return right_;
}

std::optional<Projection> SimRobot::project(double x, double y, double z, const CameraModel& cam) const {
  std::lock_guard lock(mu_);
  return sim::project(world_, head_, x, y, z, cam);
}

std::optional<Projection> project(const World& world, const HeadPose& head, double x, double y, double z,
                                  const CameraModel& cam) {
  const Pose& r = world.robot();
  // Camera yaw: the body's heading minus the pan (pan + = right = clockwise); pitch = tilt.
  const double yaw = (r.heading_deg - head.pan_deg) * kRad, pitch = head.tilt_deg * kRad;
  const double dx = x - r.x, dy = y - r.y, dz = z - world.params().camera_height_m;
  // World → camera: forward f, left l, up u.
  const double f0 = dx * std::cos(yaw) + dy * std::sin(yaw), l = -dx * std::sin(yaw) + dy * std::cos(yaw);
  const double f = f0 * std::cos(pitch) + dz * std::sin(pitch), u = -f0 * std::sin(pitch) + dz * std::cos(pitch);
  if (f < 0.05) return std::nullopt;
  const double focal = cam.width / 2.0 / std::tan(cam.hfov_deg / 2.0 * kRad);
  return Projection{cam.width / 2.0 - focal * l / f, cam.height / 2.0 - focal * u / f, f, focal / f};
}

}  // namespace minder::server::sim
