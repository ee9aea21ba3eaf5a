// Simulated laser range finders: a Hokuyo URG-04LX speaking SCIP 2.0 and a SICK LMS200, both
// scanning a world given by a hook (range in metres at a bearing, nullopt = no echo).
#pragma once

#include <functional>
#include <optional>
#include <string>

#include <minder/hardware/codec/lms200.hpp>
#include <minder/hardware/sim/device_model.hpp>
#include <minder/hardware/sim/sim_host.hpp>

namespace minder::hw::sim {

// Bearing in degrees (0 ahead, CCW positive) → range in metres. Called under the host's lock.
using RangeHook = std::function<std::optional<double>(double bearing_deg)>;

[[nodiscard]] RangeHook wall_at(double range_m);  // the same range everywhere

struct LaserDeviceState {
  bool laser_on = false;
  bool streaming = false;
  std::uint64_t scans_sent = 0;
  std::uint64_t commands = 0;
  std::uint64_t bad_commands = 0;  // unknown / malformed (answered with an error status or NAK)
};

// URG-04LX: VV, PP, II, BM, QT, RS, GD/GS, MD/MS, SS; 1024 steps/turn, steps 44..725, front 384,
// 20..5600 mm, one scan per 100 ms. Unknown commands get status 0E.
class Scip2Device final : public DeviceModel {
 public:
  struct Params {
    RangeHook range = wall_at(3.0);
    std::chrono::milliseconds scan_period{100};
  };
  explicit Scip2Device(Params p) : params_(std::move(p)) {}

  void receive(ByteView in, SimTime now, Bytes& out) override;
  void advance(SimTime now, Bytes& out) override;
  void on_replug() override;
  void set_range_hook(RangeHook h) { params_.range = std::move(h); }
  [[nodiscard]] LaserDeviceState state() const { return state_; }

 private:
  void command(const std::string& line, SimTime now, std::string& out);
  std::string scan_data(int start, int end, int cluster, int chars, SimTime now);

  struct Stream {
    std::string prefix;  // the echoed command without its scan count
    int start = 0, end = 0, cluster = 1, chars = 3, interval = 0, remaining = 0;
    bool endless = true;
    SimTime next{0};
  };
  Params params_;
  std::string line_;
  std::optional<Stream> stream_;
  LaserDeviceState state_;
};

// LMS200: 3A type, 3B variant, 20 xx mode (24 continuous, 25 on request, others accepted),
// 30 01 one scan, 31 status, 10 reset; ACK (06) before every answer, NAK (15) for unknown
// requests. Values in mm, 8 m range.
class Lms200Device final : public DeviceModel {
 public:
  struct Params {
    RangeHook range = wall_at(3.0);
    std::chrono::milliseconds scan_period{200};
  };
  explicit Lms200Device(Params p) : params_(std::move(p)) {}

  void receive(ByteView in, SimTime now, Bytes& out) override;
  void advance(SimTime now, Bytes& out) override;
  void on_replug() override;
  void set_range_hook(RangeHook h) { params_.range = std::move(h); }
  [[nodiscard]] LaserDeviceState state() const { return state_; }

 private:
  void request(const Bytes& payload, Bytes& out);
  void answer(Bytes& out, const Bytes& payload);
  Bytes measurement();

  static constexpr std::chrono::milliseconds kTelegramTimeout{50};
  Params params_;
  lms200::Framer framer_;
  SimTime last_rx_{0};
  std::uint16_t angle_ = 180, resolution_ = 50;
  SimTime next_{0};
  LaserDeviceState state_;
};

using Scip2Sim = Simulator<Scip2Device>;
using Lms200Sim = Simulator<Lms200Device>;

}  // namespace minder::hw::sim
