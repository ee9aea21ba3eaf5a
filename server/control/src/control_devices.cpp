#include <minder/server/control/control_devices.hpp>

#include <minder/hardware/devices.hpp>

#include <cstdint>
#include <limits>

namespace minder::server {
namespace {

class LiveControlDevices final : public ControlDevices {
 public:
  LiveControlDevices(hw::Devices& d, ControlClock clock) : d_(d), clock_(std::move(clock)) {}

  std::optional<std::string> link_fault() override {
    for (const char* name : {"motors", "ptz"}) {
      const auto s = d_.link_state(name);
      if (s && s->status != hw::LinkStatus::connected) return std::string("device lost: ") + name;
    }
    return std::nullopt;
  }
  PanTilt ptz_position() override {
    const auto p = d_.ptz();
    return p ? PanTilt{p->pan_deg, p->tilt_deg} : PanTilt{};
  }
  std::optional<double> aim_laser(std::optional<double> bearing_deg) override {
    d_.set_target_bearing(bearing_deg);
    return bearing_deg ? d_.target_distance(*bearing_deg) : std::nullopt;
  }
  // Staleness on the loop's clock: when the scan count last moved (the scans' wall-clock stamps
  // would not follow a simulated clock).
  bool laser_stale(std::chrono::milliseconds limit) override {
    const auto l = d_.laser();
    if (!l) return false;  // no laser configured: distance simply unknown
    const auto age = scan_age(*l);
    return !age || *age > limit;
  }
  std::optional<core::control::LaserObstacleView> laser_obstacles(const std::optional<core::control::PolarPoint>& followed,
                                                                  const std::vector<core::control::PolarPoint>& others,
                                                                  const core::control::LaserObstacleParams& p) override {
    const auto l = d_.laser();
    if (!l) return std::nullopt;
    const auto age = scan_age(*l);
    const auto scan = d_.laser_scan();
    if (!age || !scan) return core::control::LaserObstacleView{{}, std::numeric_limits<double>::infinity()};
    std::vector<core::control::PolarPoint> echoes;
    echoes.reserve(scan->ranges_m.size());
    for (std::size_t i = 0; i < scan->ranges_m.size(); ++i)
      if (const auto r = scan->ranges_m[i]) echoes.push_back({scan->bearing_deg(i), *r});
    return core::control::LaserObstacleView{core::control::with_bodies(core::control::echo_sectors(echoes, followed, p), others, p),
                                            std::chrono::duration<double>(*age).count()};
  }
  std::optional<SonarNearest> sonar_nearest() override {
    const auto s = d_.sonar();
    return s ? std::optional(s->nearest_m) : std::nullopt;
  }
  DriveCommands commanded() override {
    DriveCommands c;
    if (const auto p = d_.ptz()) c.pan_dps = p->drive_pan_dps, c.tilt_dps = p->drive_tilt_dps;
    if (const auto w = d_.wheels()) c.left = w->target_left, c.right = w->target_right;
    return c;
  }
  void safe_stop(const std::string& why) override { d_.safe_stop(why); }
  void ptz_drive(double pan_dps, double tilt_dps) override { d_.ptz_drive(pan_dps, tilt_dps); }
  void ptz_move_to(double pan_deg, double tilt_deg) override { d_.ptz_move_to(pan_deg, tilt_deg); }
  void set_wheels(double left, double right) override { d_.set_wheels(left, right); }

 private:
  // How long ago the scan count last moved, on the loop's clock; nullopt before the first scan.
  std::optional<std::chrono::steady_clock::duration> scan_age(const hw::LaserStatus& l) {
    const auto now = clock_();
    if (!last_scan_seen_ || l.scans != scans_seen_) scans_seen_ = l.scans, last_scan_seen_ = now;
    if (!l.last_scan) return std::nullopt;
    return now - *last_scan_seen_;
  }

  hw::Devices& d_;
  ControlClock clock_;
  std::uint64_t scans_seen_ = 0;                                    // the control loop's strand only
  std::optional<std::chrono::steady_clock::time_point> last_scan_seen_;
};

}  // namespace

std::shared_ptr<ControlDevices> control_devices(hw::Devices& devices, ControlClock clock) {
  return std::make_shared<LiveControlDevices>(devices, std::move(clock));
}

}  // namespace minder::server
