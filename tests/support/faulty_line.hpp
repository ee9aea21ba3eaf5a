// A simulated device behind a faulty line, for the drivers' fault tests: FaultyLine<Model> wraps a
// byte-exact simulator (the sim::Simulator host serialises every call) and, when told, floods
// the driver with garbage, or cuts the device's next output mid-frame and then stays silent
// (a stall) until released. Otherwise it passes bytes through unchanged.
#pragma once

#include <minder/hardware/sim/device_model.hpp>
#include <minder/hardware/sim/sim_host.hpp>

#include <cstdint>
#include <random>

namespace minder::test {

template <class Model>
class FaultyLine final : public hw::sim::DeviceModel {
 public:
  using Params = typename Model::Params;
  explicit FaultyLine(Params p) : inner_(std::move(p)) {}

  // `bytes` of random garbage, biased toward framing bytes, sent ahead of anything else, a
  // chunk per simulator tick.
  void flood(std::size_t bytes, std::uint32_t seed) {
    std::mt19937 rng(seed);
    std::uniform_int_distribution<int> byte(0, 255), pick(0, 3), special(0, 11);
    static constexpr std::uint8_t kSpecial[12] = {0xFF, 0x90, 0x88, 0x41, 0x51, '\n', '0', 0x02, 0x80, 0x06, 0x1B, 0x03};
    for (std::size_t i = 0; i < bytes; ++i)
      garbage_.push_back(static_cast<std::uint8_t>(pick(rng) == 0 ? kSpecial[special(rng)] : byte(rng)));
  }
  [[nodiscard]] bool flooding() const { return sent_garbage_ < garbage_.size(); }
  // The device's next output is cut after half of it, then nothing more is sent (and input is
  // ignored) until release().
  void stall_mid_frame() { cut_next_ = true; }
  void release() { stalled_ = false; }
  [[nodiscard]] bool stalled() const { return stalled_; }
  Model& inner() { return inner_; }

  void receive(hw::ByteView in, hw::sim::SimTime now, hw::Bytes& out) override {
    if (stalled_) return;
    hw::Bytes reply;
    inner_.receive(in, now, reply);
    pass(reply, out);
  }
  void advance(hw::sim::SimTime now, hw::Bytes& out) override {
    if (flooding()) {
      const std::size_t n = std::min<std::size_t>(kFloodChunk, garbage_.size() - sent_garbage_);
      out.insert(out.end(), garbage_.begin() + static_cast<std::ptrdiff_t>(sent_garbage_),
                 garbage_.begin() + static_cast<std::ptrdiff_t>(sent_garbage_ + n));
      sent_garbage_ += n;
    }
    hw::Bytes produced;
    inner_.advance(now, produced);
    if (!stalled_) pass(produced, out);
  }
  void on_replug() override { inner_.on_replug(); }

 private:
  static constexpr std::size_t kFloodChunk = 512;
  void pass(const hw::Bytes& produced, hw::Bytes& out) {
    if (produced.empty()) return;
    if (cut_next_ && produced.size() >= 2) {
      out.insert(out.end(), produced.begin(), produced.begin() + static_cast<std::ptrdiff_t>(produced.size() / 2));
      cut_next_ = false;
      stalled_ = true;
      return;
    }
    out.insert(out.end(), produced.begin(), produced.end());
  }

  Model inner_;
  hw::Bytes garbage_;
  std::size_t sent_garbage_ = 0;
  bool cut_next_ = false;
  bool stalled_ = false;
};

}  // namespace minder::test
