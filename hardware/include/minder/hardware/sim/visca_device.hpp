// A simulated Sony VISCA head (EVI-D30 or FCB-EX480C): AddressSet/IF_Clear, two command sockets,
// Pan-tiltDrive / AbsolutePosition / Home / Zoom moving at the model's speeds, inquiries, and the
// error replies of the real camera (syntax, buffer full, cancelled, no socket, not executable).
// Continuous drives complete right after their ACK; absolute moves, home and Zoom Direct complete
// when the simulated motion reaches the target.
#pragma once

#include <array>
#include <optional>

#include <minder/hardware/codec/visca.hpp>
#include <minder/hardware/ptz.hpp>
#include <minder/hardware/sim/device_model.hpp>
#include <minder/hardware/sim/sim_host.hpp>

namespace minder::hw::sim {

struct HeadState {
  double pan_deg = 0.0, tilt_deg = 0.0;
  double zoom = 0.0;            // 0 wide … 1 tele
  double pan_dps = 0.0, tilt_dps = 0.0;  // current drive velocity
  unsigned busy_sockets = 0;
  std::uint64_t commands = 0;   // packets addressed to the camera
  std::uint64_t errors_sent = 0;
  std::uint64_t discarded = 0;
};

class ViscaDevice final : public DeviceModel {
 public:
  struct Params {
    PtzModel model = PtzModel::evi_d30;
    unsigned address = 1;
  };
  explicit ViscaDevice(Params p);

  void receive(ByteView in, SimTime now, Bytes& out) override;
  void advance(SimTime now, Bytes& out) override;
  [[nodiscard]] HeadState state() const;

 private:
  enum class Job { absolute, home, zoom };
  struct Socket {
    Job job;
    double pan_target = 0, tilt_target = 0, pan_dps = 0, tilt_dps = 0;  // degrees
    double zoom_target = 0;                                             // raw
  };
  void handle(const Bytes& packet, Bytes& out);
  void handle_pan_tilt(const Bytes& m, Bytes& out);
  void handle_zoom(const Bytes& m, Bytes& out);
  void inquiry(const Bytes& m, Bytes& out);
  std::optional<unsigned> free_socket() const;
  void reply(Bytes& out, std::initializer_list<std::uint8_t> body);
  void error(Bytes& out, unsigned socket, std::uint8_t code);
  void clear();

  Params params_;
  const PtzModelSpec& spec_;
  visca::Framer framer_;
  SimTime last_{0};
  double pan_ = 0, tilt_ = 0, zoom_ = 0;  // degrees, degrees, raw
  double pan_v_ = 0, tilt_v_ = 0, zoom_v_ = 0;
  std::array<std::optional<Socket>, 2> sockets_{};
  std::uint64_t commands_ = 0, errors_ = 0;
};

using ViscaSim = Simulator<ViscaDevice>;

}  // namespace minder::hw::sim
