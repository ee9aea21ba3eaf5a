#include <minder/hardware/devices.hpp>

#include <chrono>
#include <mutex>
#include <stdexcept>
#include <utility>

#include <minder/hardware/serial_byte_port.hpp>
#include <minder/hardware/sim/laser_devices.hpp>
#include <minder/hardware/sim/rflex_device.hpp>
#include <minder/hardware/sim/servo_device.hpp>
#include <minder/hardware/sim/visca_device.hpp>
#include <minder/hardware/sim/visca_ip_sim.hpp>

namespace minder::hw {
namespace {

// Shared with the drivers' safety hooks, which may fire on a strand while Devices is going away.
struct SafetyHub {
  std::weak_ptr<MotorDriver> motors;
  std::weak_ptr<PtzDriver> ptz;
  mutable std::mutex mu;
  SafetyStatus status;

  void safe_stop(const std::string& why) {
    if (auto m = motors.lock()) m->stop_wheels();
    if (auto p = ptz.lock()) p->stop_motion();
    std::lock_guard lock(mu);
    ++status.safe_stops;
    status.last_reason = why;
    ++status.stops_by_reason[why];
  }
};

void require(bool ok, const std::string& device, const std::string& driver) {
  if (!ok) throw std::invalid_argument("devices." + device + ".driver: unknown driver \"" + driver + "\"");
}

// The PTZ's opener and the label its link state shows.
std::pair<PortOpener, std::string> ptz_opener(const PtzConfig& p) {
  const std::string endpoint = p.host + ":" + std::to_string(p.net_port);
  switch (p.transport) {
    case PtzTransport::udp: return {visca_udp_opener(p.host, p.net_port, p.ip), "udp://" + endpoint};
    case PtzTransport::tcp: return {tcp_opener(p.host, p.net_port, p.ip.connect_timeout), "tcp://" + endpoint};
    case PtzTransport::serial: break;
  }
  return {serial_port_opener(p.port, p.baud), p.port};
}

}  // namespace

const char* to_string(PtzTransport t) {
  switch (t) {
    case PtzTransport::serial: return "serial";
    case PtzTransport::udp: return "udp";
    case PtzTransport::tcp: return "tcp";
  }
  return "serial";
}

std::optional<PtzTransport> ptz_transport_from_string(std::string_view s) {
  if (s == "serial") return PtzTransport::serial;
  if (s == "udp") return PtzTransport::udp;
  if (s == "tcp") return PtzTransport::tcp;
  return std::nullopt;
}

struct Devices::Impl {
  DevicesConfig config;
  DeviceHooks hooks;
  std::shared_ptr<SafetyHub> hub = std::make_shared<SafetyHub>();

  std::unique_ptr<sim::ViscaSim> visca_sim;
  std::unique_ptr<sim::ViscaIpSim> visca_ip_sim;
  std::unique_ptr<sim::Scip2Sim> scip2_sim;
  std::unique_ptr<sim::Lms200Sim> lms200_sim;
  std::unique_ptr<sim::ServoSim> servo_sim;
  std::unique_ptr<sim::RflexSim> rflex_sim;

  std::shared_ptr<PtzDriver> ptz;
  std::shared_ptr<LaserDriver> laser;
  std::shared_ptr<MotorDriver> motors;
  std::shared_ptr<SonarDriver> sonar;
  std::vector<std::shared_ptr<Driver>> all;

  mutable std::mutex mu;
  std::optional<double> target_bearing;
  bool started = false;
  bool stopped = false;

  Impl(DevicesConfig c, DeviceHooks h) : config(std::move(c)), hooks(std::move(h)) {
    // Validate everything and make the simulators now, so a bad config fails at startup.
    sim::SimHostParams host;
    if (hooks.clock) host.clock = hooks.clock;
    if (auto& p = config.ptz) {
      require(p->driver == "visca" || p->driver == "sim", "ptz", p->driver);
      const sim::ViscaDevice::Params head{p->visca.model, p->visca.address};
      if (p->driver == "sim" && p->transport == PtzTransport::serial) {
        visca_sim = std::make_unique<sim::ViscaSim>(head, host);
        p->port = visca_sim->path();
      } else if (p->driver == "sim") {
        sim::ViscaIpSimParams ip;
        ip.transport = p->transport == PtzTransport::udp ? sim::IpTransport::udp : sim::IpTransport::tcp;
        ip.clock = host.clock;
        visca_ip_sim = std::make_unique<sim::ViscaIpSim>(head, ip);
        p->host = "127.0.0.1";
        p->net_port = visca_ip_sim->port();
      }
      // Off a daisy chain there is no AddressSet / broadcast IF_Clear.
      if (p->transport != PtzTransport::serial) p->visca.daisy_chain = false;
    }
    if (auto& l = config.laser) {
      require(l->driver == "scip2" || l->driver == "lms200" || l->driver == "sim", "laser", l->driver);
      if (l->driver == "sim") {
        require(l->sim_protocol == "scip2" || l->sim_protocol == "lms200", "laser", "sim/" + l->sim_protocol);
        if (l->sim_protocol == "scip2") {
          scip2_sim = std::make_unique<sim::Scip2Sim>(sim::Scip2Device::Params{}, host);
          l->port = scip2_sim->path();
        } else {
          lms200_sim = std::make_unique<sim::Lms200Sim>(sim::Lms200Device::Params{}, host);
          l->port = lms200_sim->path();
        }
      }
    }
    if (auto& m = config.motors) {
      require(m->driver == "pololu" || m->driver == "minissc" || m->driver == "sim", "motors", m->driver);
      if (m->driver == "pololu") m->motors.protocol = servo::Protocol::pololu;
      if (m->driver == "minissc") m->motors.protocol = servo::Protocol::minissc;
      if (m->driver == "sim") {
        servo_sim = std::make_unique<sim::ServoSim>(
            sim::ServoDevice::Params{m->motors.protocol, m->motors.minissc_us_per_step}, host);
        m->port = servo_sim->path();
      }
    }
    if (auto& s = config.sonar) {
      require(s->driver == "rflex" || s->driver == "sim", "sonar", s->driver);
      if (s->driver == "sim") {
        sim::RflexDevice::Params sp;
        sp.counts_per_m = s->rflex.counts_per_m;
        sp.first_raw_index = s->rflex.first_raw_index;
        rflex_sim = std::make_unique<sim::RflexSim>(std::move(sp), host);
        s->port = rflex_sim->path();
      }
    }
  }

  void start(const boost::asio::any_io_executor& ex) {
    const auto& link = config.link;
    const auto opener = [this](const char* device, const std::string& port, unsigned baud) {
      auto o = serial_port_opener(port, baud);
      return hooks.port_hook ? hooks.port_hook(device, std::move(o)) : o;
    };
    if (const auto& p = config.ptz) {
      auto [o, label] = ptz_opener(*p);
      ptz = make_visca_ptz(ex, hooks.port_hook ? hooks.port_hook("ptz", std::move(o)) : std::move(o), label, p->visca,
                           link);
    }
    if (const auto& l = config.laser) {
      const bool lms = l->driver == "lms200" || (l->driver == "sim" && l->sim_protocol == "lms200");
      laser = lms ? make_lms200_laser(ex, opener("laser", l->port, l->baud), l->port, l->lms200, link)
                  : make_scip2_laser(ex, opener("laser", l->port, l->baud), l->port, l->scip2, link);
    }
    if (const auto& m = config.motors)
      motors = make_servo_motors(ex, opener("motors", m->port, m->baud), m->port, m->motors, link, motor_clock());
    if (const auto& s = config.sonar)
      sonar = make_rflex_sonar(ex, opener("sonar", s->port, s->baud), s->port, s->rflex, link);
    hub->motors = motors;
    hub->ptz = ptz;
    for (const std::shared_ptr<Driver>& d : {std::shared_ptr<Driver>(ptz), std::shared_ptr<Driver>(laser),
                                            std::shared_ptr<Driver>(motors), std::shared_ptr<Driver>(sonar)}) {
      if (!d) continue;
      d->set_safety_hook([weak = std::weak_ptr<SafetyHub>(hub)](const std::string& what) {
        if (auto h = weak.lock()) h->safe_stop(what);
      });
      all.push_back(d);
    }
    for (const auto& d : all) d->start();
  }

  // The robot's time for the motor driver: the hooks' clock as a steady time point.
  [[nodiscard]] MotorClock motor_clock() const {
    if (!hooks.clock) return {};
    return [clock = hooks.clock] {
      return std::chrono::steady_clock::time_point(std::chrono::duration_cast<std::chrono::steady_clock::duration>(clock()));
    };
  }

  void stop() {
    hub->safe_stop("shutdown");
    std::vector<std::future<void>> pending;
    for (const auto& d : all) pending.push_back(d->stop());
    const auto budget = config.link.stop_flush_timeout + std::chrono::milliseconds(500);
    for (auto& f : pending) f.wait_for(budget);
  }
};

Devices::Devices(DevicesConfig config, DeviceHooks hooks) : impl_(std::make_unique<Impl>(std::move(config), std::move(hooks))) {}

Devices::~Devices() { stop(); }

void Devices::start(const boost::asio::any_io_executor& executor) {
  std::lock_guard lock(impl_->mu);
  if (impl_->started) return;
  impl_->started = true;
  impl_->start(executor);
}

void Devices::stop() {
  {
    std::lock_guard lock(impl_->mu);
    if (!impl_->started || impl_->stopped) return;
    impl_->stopped = true;
  }
  impl_->stop();
}

void Devices::safe_stop(const std::string& why) { impl_->hub->safe_stop(why); }

std::vector<std::string> Devices::names() const {
  std::vector<std::string> n;
  if (impl_->config.ptz) n.emplace_back("ptz");
  if (impl_->config.laser) n.emplace_back("laser");
  if (impl_->config.motors) n.emplace_back("motors");
  if (impl_->config.sonar) n.emplace_back("sonar");
  return n;
}

std::vector<LinkState> Devices::link_states() const {
  std::vector<LinkState> out;
  for (const auto& d : impl_->all) out.push_back(d->link_state());
  return out;
}

std::optional<LinkState> Devices::link_state(std::string_view name) const {
  for (const auto& d : impl_->all) {
    auto s = d->link_state();
    if (s.name == name) return s;
  }
  return std::nullopt;
}

SafetyStatus Devices::safety() const {
  std::lock_guard lock(impl_->hub->mu);
  return impl_->hub->status;
}

std::optional<PtzStatus> Devices::ptz() const {
  if (!impl_->ptz) return std::nullopt;
  return impl_->ptz->status();
}

std::optional<LaserStatus> Devices::laser() const {
  if (!impl_->laser) return std::nullopt;
  LaserStatus s;
  s.scans = impl_->laser->scans_received();
  {
    std::lock_guard lock(impl_->mu);
    s.target_bearing_deg = impl_->target_bearing;
  }
  if (const auto scan = impl_->laser->last_scan()) {
    s.last_scan = summarize(*scan);
    if (s.target_bearing_deg) s.target_distance_m = hw::target_distance(*scan, *s.target_bearing_deg);
  }
  return s;
}

std::shared_ptr<const LaserScan> Devices::laser_scan() const {
  return impl_->laser ? impl_->laser->last_scan() : nullptr;
}

std::optional<double> Devices::target_distance(double bearing_deg, double half_window_deg) const {
  const auto scan = laser_scan();
  if (!scan) return std::nullopt;
  return hw::target_distance(*scan, bearing_deg, half_window_deg);
}

void Devices::set_target_bearing(std::optional<double> bearing_deg) {
  std::lock_guard lock(impl_->mu);
  impl_->target_bearing = bearing_deg;
}

std::optional<WheelCommands> Devices::wheels() const {
  if (!impl_->motors) return std::nullopt;
  return impl_->motors->commands();
}

std::optional<SonarSectors> Devices::sonar() const {
  if (!impl_->sonar) return std::nullopt;
  return impl_->sonar->sectors();
}

void Devices::ptz_drive(double pan_dps, double tilt_dps) {
  if (impl_->ptz) impl_->ptz->drive(pan_dps, tilt_dps);
}
void Devices::ptz_move_to(double pan_deg, double tilt_deg) {
  if (impl_->ptz) impl_->ptz->move_to(pan_deg, tilt_deg);
}
void Devices::ptz_home() {
  if (impl_->ptz) impl_->ptz->home();
}
void Devices::ptz_zoom(double fraction) {
  if (impl_->ptz) impl_->ptz->zoom_to(fraction);
}
void Devices::set_wheels(double left, double right) {
  if (impl_->motors) impl_->motors->set_wheels(left, right);
}

sim::ViscaSim* Devices::ptz_simulator() { return impl_->visca_sim.get(); }
sim::ViscaIpSim* Devices::ptz_ip_simulator() { return impl_->visca_ip_sim.get(); }
sim::Scip2Sim* Devices::scip2_simulator() { return impl_->scip2_sim.get(); }
sim::Lms200Sim* Devices::lms200_simulator() { return impl_->lms200_sim.get(); }
sim::ServoSim* Devices::servo_simulator() { return impl_->servo_sim.get(); }
sim::RflexSim* Devices::rflex_simulator() { return impl_->rflex_sim.get(); }

}  // namespace minder::hw
