// Pan-tilt-zoom head over Sony VISCA: model tables (limits, speed steps, zoom range), the driver's
// parameters and published status, and the driver itself.
//
// The driver runs AddressSet + IF_Clear (broadcast) on every connect — or, off a daisy chain (VISCA
// over IP, where the camera address is fixed at 1 and broadcasts are not available), IF_Clear to
// the camera — keeps the two VISCA sockets' bookkeeping
// (ACK → busy, completion/cancel → free, cancelling before a third command or before a drive that
// would collide with a running absolute move), dispatches every reply by type so completions may
// arrive interleaved, polls the position (a move the polls see on its target twice in a row is over
// even if its completion was lost on the network), and gives every request a reply deadline.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include <minder/hardware/driver.hpp>

namespace minder::hw {

enum class PtzModel { evi_d30, fcb_ex480c };

[[nodiscard]] const char* to_string(PtzModel m);
[[nodiscard]] std::optional<PtzModel> ptz_model_from_string(std::string_view s);  // "evi-d30", "fcb-ex480c"

struct PtzModelSpec {
  bool pan_tilt = true;
  double pan_min_deg = -100.0, pan_max_deg = 100.0;
  double tilt_min_deg = -25.0, tilt_max_deg = 25.0;
  double pan_counts_per_deg = 8.8, tilt_counts_per_deg = 12.0;
  std::uint8_t max_pan_step = 0x18, max_tilt_step = 0x14;
  double pan_min_dps = 3.3, pan_max_dps = 80.0;    // speed at step 1 and at the top step, linear between
  double tilt_min_dps = 2.5, tilt_max_dps = 50.0;
  std::uint16_t zoom_max = 0x03FF;                 // tele end of Zoom Direct
  double zoom_travel_s = 2.0;                       // wide → tele at full speed (simulator)
};

[[nodiscard]] const PtzModelSpec& model_spec(PtzModel m);
[[nodiscard]] double pan_speed_dps(const PtzModelSpec& s, std::uint8_t step);
[[nodiscard]] double tilt_speed_dps(const PtzModelSpec& s, std::uint8_t step);
// Nearest step for a speed magnitude, at least 1, at most the model's top step.
[[nodiscard]] std::uint8_t pan_speed_step(const PtzModelSpec& s, double dps);
[[nodiscard]] std::uint8_t tilt_speed_step(const PtzModelSpec& s, double dps);

struct ViscaParams {
  unsigned address = 1;
  PtzModel model = PtzModel::evi_d30;
  std::chrono::milliseconds reply_timeout{1000};  // ACK / inquiry answer
  std::chrono::milliseconds poll_period{200};     // position inquiries
  unsigned max_timeouts = 3;                      // consecutive timeouts before the link is failed
  // true: RS-232 daisy chain, handshake AddressSet + IF_Clear broadcast. false: a network camera,
  // handshake IF_Clear to `address` (8x 01 00 01 FF → z0 50 FF).
  bool daisy_chain = true;

  bool operator==(const ViscaParams&) const = default;
};

struct PtzStatus {
  PtzModel model = PtzModel::evi_d30;
  bool pan_tilt = true;
  std::optional<double> pan_deg;    // last reported by the camera
  std::optional<double> tilt_deg;
  std::optional<double> zoom;       // 0 = wide … 1 = tele
  std::optional<std::uint16_t> zoom_raw;
  double drive_pan_dps = 0.0;       // the drive last commanded (0 = stopped)
  double drive_tilt_dps = 0.0;
  bool moving = false;              // an absolute move / home is running
  unsigned busy_sockets = 0;
  std::string last_device_error;    // last error reply or local rejection
  std::optional<std::chrono::system_clock::time_point> updated;
};

// Commands are fire-and-forget from any thread (posted to the strand); newer drive/move requests
// replace older ones not yet sent.
class PtzDriver : public virtual Driver {
 public:
  // Signed speeds in °/s (pan + = right, tilt + = up); (0, 0) stops. Quantised to the model's steps.
  virtual void drive(double pan_dps, double tilt_dps) = 0;
  // Absolute pan/tilt in degrees, clamped to the model's limits, at the top speed.
  virtual void move_to(double pan_deg, double tilt_deg) = 0;
  virtual void home() = 0;
  // Zoom Direct, 0 = wide … 1 = tele.
  virtual void zoom_to(double fraction) = 0;
  // Safe state: cancel running moves, stop the drive and the zoom.
  virtual void stop_motion() = 0;
  [[nodiscard]] virtual PtzStatus status() const = 0;
};

[[nodiscard]] std::shared_ptr<PtzDriver> make_visca_ptz(const boost::asio::any_io_executor& executor,
                                                        PortOpener opener, std::string port_label,
                                                        ViscaParams params, LinkParams link = {});

}  // namespace minder::hw
