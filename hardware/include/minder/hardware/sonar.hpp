// Sonar ring over rFLEX (Magellan Pro, 16 sonars) and the multimodal paper's local map for
// obstacle avoidance: 32 sectors of 11.25°, the nearest obstacle per sector.
#pragma once

#include <array>
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <minder/hardware/driver.hpp>

namespace minder::hw {

inline constexpr std::size_t kSonarCount = 16;
inline constexpr std::size_t kSectorCount = 32;
inline constexpr double kSectorWidthDeg = 360.0 / kSectorCount;  // 11.25°

struct SonarGeometry {
  double first_bearing_deg = 0.0;    // sonar 0 (0 = ahead, CCW positive)
  double spacing_deg = 22.5;         // between consecutive sonars, CCW
  double beam_half_width_deg = 15.0; // a reading covers sectors whose centre lies within this
  double min_range_m = 0.15;         // below: ringing, above max: no echo
  double max_range_m = 6.0;

  bool operator==(const SonarGeometry&) const = default;
};

// Sector k is centred on bearing k · 11.25° (sector 0 straight ahead, CCW); bearings in (-180, 180].
struct SonarSectors {
  std::array<std::optional<double>, kSectorCount> nearest_m{};
  std::array<std::optional<double>, kSonarCount> ranges_m{};  // per sonar, as last reported
  std::chrono::system_clock::time_point stamp{};
  [[nodiscard]] static double sector_bearing_deg(std::size_t k);
};

// Pure: the local map from per-sonar ranges (nullopt = no echo).
[[nodiscard]] std::array<std::optional<double>, kSectorCount> sonar_sectors(
    const std::array<std::optional<double>, kSonarCount>& ranges_m, const SonarGeometry& g = {});

struct RflexSonarParams {
  SonarGeometry geometry{};
  double counts_per_m = 1476.0;       // raw range units (RANGE_CONVERSION)
  unsigned first_raw_index = 0;       // raw index of sonar 0 (bank · 16 + transducer)
  std::chrono::milliseconds report_timeout{1000};
  unsigned max_timeouts = 3;

  bool operator==(const RflexSonarParams&) const = default;
};

class SonarDriver : public virtual Driver {
 public:
  // Any thread. nullopt until a report arrived.
  [[nodiscard]] virtual std::optional<SonarSectors> sectors() const = 0;
};

[[nodiscard]] std::shared_ptr<SonarDriver> make_rflex_sonar(const boost::asio::any_io_executor& executor,
                                                            PortOpener opener, std::string port_label,
                                                            RflexSonarParams params, LinkParams link = {});

}  // namespace minder::hw
