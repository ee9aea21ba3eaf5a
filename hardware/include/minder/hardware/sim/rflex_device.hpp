// A simulated rFLEX sonar ring (Magellan Pro, 16 sonars): after "sonar run" on, one SONAR_REPORT
// with all 16 readings every `report_period`; ranges come from a hook per sonar index.
#pragma once

#include <functional>
#include <optional>

#include <minder/hardware/codec/rflex.hpp>
#include <minder/hardware/sim/device_model.hpp>
#include <minder/hardware/sim/sim_host.hpp>

namespace minder::hw::sim {

// Sonar index 0..15 → range in metres (nullopt = no echo). Called under the host's lock.
using SonarHook = std::function<std::optional<double>(unsigned sonar)>;

struct SonarDeviceState {
  bool running = false;
  std::uint64_t reports_sent = 0;
  std::uint64_t packets = 0;
  std::uint64_t discarded = 0;
};

class RflexDevice final : public DeviceModel {
 public:
  struct Params {
    SonarHook range = [](unsigned) { return std::optional<double>(2.5); };
    double counts_per_m = 1476.0;
    unsigned first_raw_index = 0;
    std::chrono::milliseconds report_period{100};
  };
  explicit RflexDevice(Params p) : params_(std::move(p)) {}

  void receive(ByteView in, SimTime now, Bytes& out) override;
  void advance(SimTime now, Bytes& out) override;
  void on_replug() override { state_.running = false; }
  void set_range_hook(SonarHook h) { params_.range = std::move(h); }
  [[nodiscard]] SonarDeviceState state() const { return state_; }

 private:
  Params params_;
  rflex::Framer framer_;
  SimTime next_{0};
  std::uint32_t timestamp_ = 0;
  SonarDeviceState state_;
};

using RflexSim = Simulator<RflexDevice>;

}  // namespace minder::hw::sim
