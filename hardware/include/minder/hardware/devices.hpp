// hw::Devices — the robot's device links as the server sees them. Built from a plain DevicesConfig
// (each of ptz / laser / motors / sonar optional; driver "sim" = the in-process simulator behind a
// pty — or, for a PTZ on transport udp / tcp, on a loopback port — driven through the same code as
// real hardware), started on an executor.
//
// Safety: safe_stop() stops the wheels and the PTZ drive. It runs on stop(), when the motor
// watchdog expires, and when any link is lost or fails (SafetyHook of every driver).
//
// Thread-safety: every member may be called from any thread once start() has returned (start()
// itself happens-before the others: call it from the thread that built the object). stop() and the
// destructor block (bounded) waiting for the drivers, so they must not run on the executor's only
// thread.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <boost/asio/any_io_executor.hpp>

#include <minder/hardware/codec/visca_ip.hpp>
#include <minder/hardware/laser.hpp>
#include <minder/hardware/link_state.hpp>
#include <minder/hardware/motors.hpp>
#include <minder/hardware/ptz.hpp>
#include <minder/hardware/sonar.hpp>
#include <minder/hardware/visca_ip_port.hpp>
#include <minder/hardware/sim/clock.hpp>

namespace minder::hw {

namespace sim {
template <class Model>
class Simulator;
class ViscaDevice;
class ViscaIpSim;
class Scip2Device;
class Lms200Device;
class ServoDevice;
class RflexDevice;
}  // namespace sim

enum class PtzTransport { serial, udp, tcp };  // RS-232, Sony VISCA over IP, raw VISCA on TCP

[[nodiscard]] const char* to_string(PtzTransport t);
[[nodiscard]] std::optional<PtzTransport> ptz_transport_from_string(std::string_view s);  // "serial", "udp", "tcp"

struct PtzConfig {
  std::string driver = "visca";  // "visca" | "sim"
  PtzTransport transport = PtzTransport::serial;
  std::string port = "/dev/ttyUSB0";  // serial device
  unsigned baud = 9600;
  std::string host;                   // udp / tcp: the camera's address or name
  std::uint16_t net_port = visca_ip::kDefaultPort;
  ViscaIpParams ip{};                 // udp: retransmission; tcp: connect deadline
  ViscaParams visca{};                // address, model, timeouts

  bool operator==(const PtzConfig&) const = default;
};

struct LaserConfig {
  std::string driver = "scip2";  // "scip2" | "lms200" | "sim"
  std::string sim_protocol = "scip2";  // protocol the simulator speaks when driver == "sim"
  std::string port = "/dev/ttyACM0";
  unsigned baud = 19200;
  Scip2Params scip2{};
  Lms200Params lms200{};

  bool operator==(const LaserConfig&) const = default;
};

struct MotorsConfig {
  std::string driver = "pololu";  // "pololu" | "minissc" | "sim" (protocol from motors.protocol)
  std::string port = "/dev/ttyUSB1";
  unsigned baud = 9600;
  MotorParams motors{};

  bool operator==(const MotorsConfig&) const = default;
};

struct SonarConfig {
  std::string driver = "rflex";  // "rflex" | "sim"
  std::string port = "/dev/ttyUSB2";
  unsigned baud = 115200;
  RflexSonarParams rflex{};

  bool operator==(const SonarConfig&) const = default;
};

// Given a device name ("ptz", "laser", "motors", "sonar") and the opener the config calls for,
// returns the opener to use: how recording wraps every port and replay substitutes the recording.
using PortHook = std::function<PortOpener(const std::string& device, PortOpener configured)>;

struct DevicesConfig {
  std::optional<PtzConfig> ptz;
  std::optional<LaserConfig> laser;
  std::optional<MotorsConfig> motors;
  std::optional<SonarConfig> sonar;
  LinkParams link{};

  bool operator==(const DevicesConfig&) const = default;
};

// What a composition injects into the device set besides its config.
struct DeviceHooks {
  PortHook port_hook;  // empty = the configured openers as they are
  // The robot's time: of the "sim" drivers' simulators (motion, scan and report schedules) and of
  // the motor driver's watchdog and ramp; empty = real time. A simulated robot passes its world
  // clock, so the devices move, and are watched, in simulated time.
  sim::SimClock clock;
};

struct LaserStatus {
  std::optional<ScanSummary> last_scan;
  std::uint64_t scans = 0;
  std::optional<double> target_bearing_deg;  // as last given to set_target_bearing()
  std::optional<double> target_distance_m;   // for that bearing, in the last scan
};

struct SafetyStatus {
  std::uint64_t safe_stops = 0;
  std::string last_reason;
  std::map<std::string, std::uint64_t> stops_by_reason;  // every safe_stop() so far, by its `why`
};

class Devices {
 public:
  // Throws std::invalid_argument for an unknown driver name, std::system_error when a simulator
  // cannot get a pty. Nothing is opened before start().
  explicit Devices(DevicesConfig config, DeviceHooks hooks = {});
  ~Devices();
  Devices(const Devices&) = delete;
  Devices& operator=(const Devices&) = delete;

  void start(const boost::asio::any_io_executor& executor);
  // Safe state, written out, ports closed. Blocks until done (bounded by link.stop_flush_timeout per
  // device); idempotent; also run by the destructor.
  void stop();
  // Wheels stopped (no ramp) and PTZ drive stopped / moves cancelled. `why` is recorded.
  void safe_stop(const std::string& why);

  [[nodiscard]] std::vector<std::string> names() const;  // configured devices, in ptz/laser/motors/sonar order
  [[nodiscard]] std::vector<LinkState> link_states() const;
  [[nodiscard]] std::optional<LinkState> link_state(std::string_view name) const;
  [[nodiscard]] SafetyStatus safety() const;

  [[nodiscard]] std::optional<PtzStatus> ptz() const;
  [[nodiscard]] std::optional<LaserStatus> laser() const;
  [[nodiscard]] std::shared_ptr<const LaserScan> laser_scan() const;
  [[nodiscard]] std::optional<double> target_distance(double bearing_deg,
                                                      double half_window_deg = kTargetHalfWindowDeg) const;
  void set_target_bearing(std::optional<double> bearing_deg);
  [[nodiscard]] std::optional<WheelCommands> wheels() const;
  [[nodiscard]] std::optional<SonarSectors> sonar() const;

  // Commands; ignored when the device is not configured.
  void ptz_drive(double pan_dps, double tilt_dps);
  void ptz_move_to(double pan_deg, double tilt_deg);
  void ptz_home();
  void ptz_zoom(double fraction);
  void set_wheels(double left, double right);

  // The simulators behind "sim" drivers (nullptr otherwise), for the simulated robot and tests.
  [[nodiscard]] sim::Simulator<sim::ViscaDevice>* ptz_simulator();      // ptz sim on transport serial
  [[nodiscard]] sim::ViscaIpSim* ptz_ip_simulator();                    // ptz sim on transport udp / tcp
  [[nodiscard]] sim::Simulator<sim::Scip2Device>* scip2_simulator();
  [[nodiscard]] sim::Simulator<sim::Lms200Device>* lms200_simulator();
  [[nodiscard]] sim::Simulator<sim::ServoDevice>* servo_simulator();
  [[nodiscard]] sim::Simulator<sim::RflexDevice>* rflex_simulator();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace minder::hw
