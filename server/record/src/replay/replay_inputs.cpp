#include <minder/server/replay/replay_inputs.hpp>

#include <map>

namespace minder::server {
namespace {

class RecordingFrameSource final : public core::FrameSource {
 public:
  RecordingFrameSource(std::shared_ptr<const Recording> r, hw::ReplayPacing pacing, std::function<void()> on_end)
      : r_(std::move(r)), pacing_(pacing), on_end_(std::move(on_end)) {}

  std::optional<core::Frame> next() override {
    if (at_ >= r_->frames.size()) {
      if (on_end_) std::exchange(on_end_, {})();
      return std::nullopt;
    }
    const auto& f = r_->frames[at_++];
    return core::Frame{f.seq, f.t, load_frame(f)};
  }
  // FrameCapture paces at a constant rate: the recording's mean rate is the closest to its timeline.
  double fps() const override {
    const auto& f = r_->frames;
    if (pacing_ == hw::ReplayPacing::as_fast_as_possible || f.size() < 2 || f.back().t <= f.front().t) return 0.0;
    return static_cast<double>(f.size() - 1) / (f.back().t - f.front().t);
  }
  bool live() const override { return false; }
  std::string description() const override { return "recording:" + r_->dir.string(); }

 private:
  std::shared_ptr<const Recording> r_;
  hw::ReplayPacing pacing_;
  std::function<void()> on_end_;
  std::size_t at_ = 0;
};

}  // namespace

std::unique_ptr<core::FrameSource> recording_frame_source(std::shared_ptr<const Recording> recording, hw::ReplayPacing pacing,
                                                          std::function<void()> on_end) {
  return std::make_unique<RecordingFrameSource>(std::move(recording), pacing, std::move(on_end));
}

void use_recorded_links(hw::DevicesConfig& devices, hw::DeviceHooks& hooks, const Recording& recording,
                        hw::ReplayPacing pacing, std::chrono::steady_clock::time_point origin) {
  if (devices.ptz && devices.ptz->driver == "sim") devices.ptz->driver = "visca";
  if (devices.laser && devices.laser->driver == "sim") devices.laser->driver = devices.laser->sim_protocol;
  if (devices.motors && devices.motors->driver == "sim")
    devices.motors->driver = devices.motors->motors.protocol == hw::servo::Protocol::pololu ? "pololu" : "minissc";
  if (devices.sonar && devices.sonar->driver == "sim") devices.sonar->driver = "rflex";
  std::map<std::string, std::shared_ptr<hw::ReplayLine>> lines;
  for (const auto& link : recording.links) lines[link.device] = std::make_shared<hw::ReplayLine>(link, pacing, origin);
  hooks.port_hook = [lines](const std::string& device, hw::PortOpener configured) {
    const auto it = lines.find(device);
    return it == lines.end() ? configured : hw::replay_opener(it->second);
  };
}

}  // namespace minder::server
