// Laser range finders: the scan value type, the pure "target distance" query of Fahn & Wang's
// follower, and drivers for Hokuyo SCIP 2.0 (URG-04LX) and SICK LMS200.
//
// Bearings are degrees, 0 = straight ahead, counter-clockwise (left) positive, as the tracker gives them.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <minder/hardware/driver.hpp>

namespace minder::hw {

struct LaserScan {
  double angle_min_deg = 0.0;        // bearing of ranges[0]
  double angle_increment_deg = 0.0;  // between consecutive ranges
  std::vector<std::optional<float>> ranges_m;  // nullopt = no valid echo
  std::uint32_t device_timestamp_ms = 0;
  std::chrono::system_clock::time_point stamp{};

  [[nodiscard]] double bearing_deg(std::size_t i) const { return angle_min_deg + angle_increment_deg * static_cast<double>(i); }
};

struct ScanSummary {
  std::size_t count = 0;
  std::size_t valid = 0;
  double angle_min_deg = 0.0, angle_max_deg = 0.0;
  std::optional<double> nearest_m;
  std::optional<double> nearest_bearing_deg;
  std::chrono::system_clock::time_point stamp{};
};

[[nodiscard]] ScanSummary summarize(const LaserScan& scan);

// Range of the person in front within ±half_window of `bearing_deg`: the nearest valid echo in that
// window (the person is the closest thing along the line the tracker points at). nullopt when no
// beam of the scan in the window has an echo.
inline constexpr double kTargetHalfWindowDeg = 10.0;
[[nodiscard]] std::optional<double> target_distance(const LaserScan& scan, double bearing_deg,
                                                    double half_window_deg = kTargetHalfWindowDeg);

enum class ScanMode { continuous, on_demand };

struct Scip2Params {
  ScanMode mode = ScanMode::continuous;        // MD stream, or GD every poll_period
  std::chrono::milliseconds poll_period{100};
  std::chrono::milliseconds reply_timeout{1000};
  std::chrono::milliseconds scan_timeout{1600};  // silence tolerated on the MD stream (16 scan periods)
  int cluster = 1;
  unsigned max_timeouts = 3;

  bool operator==(const Scip2Params&) const = default;
};

struct Lms200Params {
  ScanMode mode = ScanMode::continuous;        // mode 24 stream, or "30 01" every poll_period
  std::chrono::milliseconds poll_period{200};
  std::chrono::milliseconds reply_timeout{1000};
  std::chrono::milliseconds scan_timeout{3000};
  std::uint16_t angle_deg = 180;               // 100 or 180
  std::uint16_t resolution_centideg = 50;      // 25, 50 or 100
  unsigned max_timeouts = 3;

  bool operator==(const Lms200Params&) const = default;
};

class LaserDriver : public virtual Driver {
 public:
  // Any thread. nullptr until the first scan arrived.
  [[nodiscard]] virtual std::shared_ptr<const LaserScan> last_scan() const = 0;
  [[nodiscard]] virtual std::uint64_t scans_received() const = 0;
};

[[nodiscard]] std::shared_ptr<LaserDriver> make_scip2_laser(const boost::asio::any_io_executor& executor,
                                                            PortOpener opener, std::string port_label,
                                                            Scip2Params params, LinkParams link = {});
[[nodiscard]] std::shared_ptr<LaserDriver> make_lms200_laser(const boost::asio::any_io_executor& executor,
                                                             PortOpener opener, std::string port_label,
                                                             Lms200Params params, LinkParams link = {});

}  // namespace minder::hw
