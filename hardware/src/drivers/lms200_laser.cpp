// SICK LMS200 driver: type request (3A) → variant (3B) → operating mode, then either the mode-24
// stream of B0 telegrams or "30 01" polls. Responses are matched by the 0x80 rule (reply code =
// request code + 0x80); the single-byte ACK/NAK in front of them is counted, a NAK as device error.
#include <variant>

#include <minder/hardware/codec/lms200.hpp>

#include "laser_base.hpp"

namespace minder::hw {
namespace {

enum class Phase { idle, type, variant, mode, streaming, polling };

class Lms200Laser final : public detail::LaserBase {
 public:
  Lms200Laser(const net::any_io_executor& ex, PortOpener opener, std::string port, Lms200Params p, LinkParams link)
      : LaserBase(ex, std::move(opener), link, detail::link_identity("laser", "lms200", std::move(port))), params_(p) {}

 private:
  void on_open() override { request(lms200::type_request(), 0xBA, Phase::type); }

  void on_down() override {
    phase_ = Phase::idle;
    rearming_ = false;
    timeouts_in_row_ = 0;
    framer_ = lms200::Framer{};
  }

  void on_stop() override {
    if (phase_ != Phase::idle) send(lms200::set_mode(lms200::kModeOnRequest));
  }

  void on_tick() override {
    if (phase_ == Phase::polling && !awaiting_) {
      awaiting_ = true;
      send(lms200::request_scan());
      expect_within(params_.reply_timeout, [this] { on_timeout(); });
    }
  }

  void on_bytes(ByteView bytes) override {
    const auto before = framer_.discarded();
    for (auto& event : framer_.feed(bytes)) {
      if (std::holds_alternative<lms200::Nak>(event)) {
        note_device_error();
      } else if (const auto* t = std::get_if<lms200::Telegram>(&event)) {
        if (!handle(*t)) note_discarded(t->payload.size() + 6);
      }
      if (!is_open()) return;
    }
    note_discarded(framer_.discarded() - before);
  }

  void request(Bytes telegram, std::uint8_t reply_code, Phase phase) {
    phase_ = phase;
    expected_ = reply_code;
    send(std::move(telegram));
    expect_within(params_.reply_timeout, [this] { on_timeout(); });
  }

  void on_timeout() {
    awaiting_ = false;
    if (phase_ != Phase::streaming && phase_ != Phase::polling && !rearming_) {
      fail(LinkStatus::error, "no LMS200 reply");
      return;
    }
    if (++timeouts_in_row_ >= params_.max_timeouts) {
      fail(LinkStatus::error, "laser stopped sending scans");
      return;
    }
    if (phase_ == Phase::streaming || rearming_) {
      rearming_ = true;
      request(lms200::set_mode(lms200::kModeContinuous), 0xA0, Phase::mode);
    }
  }

  bool handle(const lms200::Telegram& t) {
    if (t.address != lms200::kReplyAddress || t.payload.empty()) return false;
    const std::uint8_t code = t.payload[0];
    if (code == 0xB0 && (phase_ == Phase::streaming || phase_ == Phase::polling || phase_ == Phase::mode)) return on_scan(t);
    if (code != expected_) return false;
    switch (phase_) {
      case Phase::type:
        note_message();
        met_deadline();
        request(lms200::set_variant(params_.angle_deg, params_.resolution_centideg), 0xBB, Phase::variant);
        return true;
      case Phase::variant:
        note_message();
        met_deadline();
        if (t.payload.size() < 2 || t.payload[1] == 0) {
          fail(LinkStatus::error, "LMS200 rejected the scan variant");
          return true;
        }
        request(lms200::set_mode(params_.mode == ScanMode::continuous ? lms200::kModeContinuous
                                                                      : lms200::kModeOnRequest),
                0xA0, Phase::mode);
        return true;
      case Phase::mode:
        note_message();
        rearming_ = false;
        if (t.payload.size() < 2 || t.payload[1] != 0) {
          fail(LinkStatus::error, "LMS200 refused the operating mode");
          return true;
        }
        mark_ready();
        if (params_.mode == ScanMode::continuous) {
          phase_ = Phase::streaming;
          expect_within(params_.scan_timeout, [this] { on_timeout(); });
        } else {
          phase_ = Phase::polling;
          met_deadline();
          start_ticker(params_.poll_period);
        }
        return true;
      default: return false;
    }
  }

  bool on_scan(const lms200::Telegram& t) {
    auto decoded = lms200::decode_measurement(t.payload);
    if (!decoded) return false;
    note_message();
    timeouts_in_row_ = 0;
    awaiting_ = false;
    rearming_ = false;
    LaserScan scan;
    const std::size_t n = decoded->ranges_m.size();
    // The LMS sweeps right to left; the middle beam is straight ahead.
    scan.angle_increment_deg = n > 1 ? static_cast<double>(params_.angle_deg) / static_cast<double>(n - 1) : 0.0;
    scan.angle_min_deg = -static_cast<double>(params_.angle_deg) / 2.0;
    scan.ranges_m = std::move(decoded->ranges_m);
    publish_scan(std::move(scan));
    if (phase_ == Phase::streaming)
      expect_within(params_.scan_timeout, [this] { on_timeout(); });
    else if (phase_ == Phase::polling)
      met_deadline();
    return true;
  }

  Lms200Params params_;
  lms200::Framer framer_;
  Phase phase_ = Phase::idle;
  std::uint8_t expected_ = 0;
  bool awaiting_ = false;
  bool rearming_ = false;  // the stream went quiet and mode 24 is being re-sent
  unsigned timeouts_in_row_ = 0;
};

}  // namespace

std::shared_ptr<LaserDriver> make_lms200_laser(const boost::asio::any_io_executor& executor, PortOpener opener,
                                               std::string port_label, Lms200Params params, LinkParams link) {
  return std::make_shared<Lms200Laser>(executor, std::move(opener), std::move(port_label), params, link);
}

}  // namespace minder::hw
