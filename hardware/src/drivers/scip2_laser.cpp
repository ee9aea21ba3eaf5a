// Hokuyo SCIP 2.0 driver: QT → PP → BM, then an endless MD stream or GD polls. Every response is
// matched to the command by its echo line, so leftovers of an earlier session (e.g. MD scans still
// in the pipe after a reconnect) are discarded instead of being mistaken for answers.
#include <algorithm>
#include <cstdlib>
#include <map>
#include <string>

#include <minder/hardware/codec/scip2.hpp>

#include "laser_base.hpp"

namespace minder::hw {
namespace {

enum class Phase { idle, quit, params, laser_on, stream_ack, streaming, polling };

class Scip2Laser final : public detail::LaserBase {
 public:
  Scip2Laser(const net::any_io_executor& ex, PortOpener opener, std::string port, Scip2Params p, LinkParams link)
      : LaserBase(ex, std::move(opener), link, detail::link_identity("laser", "scip2", std::move(port))), params_(p) {}

 private:
  void on_open() override {
    // A lone LF first flushes any half-typed command the sensor might still hold.
    send(Bytes{'\n'});
    command("QT", Phase::quit);
  }

  void on_down() override {
    phase_ = Phase::idle;
    awaiting_ = false;
    timeouts_in_row_ = 0;
    framer_ = scip2::Framer{};
  }

  void on_stop() override {
    if (phase_ != Phase::idle) send(to_bytes("QT\n"));
  }

  void on_tick() override {
    if (phase_ == Phase::polling && !awaiting_) {
      awaiting_ = true;
      send(to_bytes(gd_));
      expect_within(params_.reply_timeout, [this] { on_timeout(); });
    }
  }

  void on_bytes(ByteView bytes) override {
    const auto before = framer_.discarded();
    const std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    for (const auto& block : framer_.feed(text)) {
      const auto r = scip2::parse_response(block);
      if (!r || !handle(*r)) note_discarded(block.size() + 2);
      if (!is_open()) return;
    }
    note_discarded(framer_.discarded() - before);
  }

  static Bytes to_bytes(const std::string& s) { return Bytes(s.begin(), s.end()); }

  void command(const std::string& cmd, Phase phase) {
    phase_ = phase;
    expected_echo_ = cmd;
    send(to_bytes(cmd + "\n"));
    expect_within(params_.reply_timeout, [this] { on_timeout(); });
  }

  void on_timeout() {
    awaiting_ = false;
    const bool scanning = phase_ == Phase::streaming || phase_ == Phase::stream_ack || phase_ == Phase::polling;
    if (!scanning) {
      fail(LinkStatus::error, "no SCIP 2.0 reply to " + expected_echo_);
      return;
    }
    if (++timeouts_in_row_ >= params_.max_timeouts) {
      fail(LinkStatus::error, "laser stopped sending scans");
      return;
    }
    if (phase_ != Phase::polling) {
      // Re-arm the stream; the sensor may have dropped it (e.g. a laser check, status 21–49).
      command(md_.substr(0, md_.size() - 1), Phase::stream_ack);
    }
  }

  int field(const std::map<std::string, std::string>& f, const char* name, int fallback) {
    const auto it = f.find(name);
    if (it == f.end()) return fallback;
    char* end = nullptr;
    const long v = std::strtol(it->second.c_str(), &end, 10);
    return end == it->second.c_str() ? fallback : static_cast<int>(v);
  }

  bool handle(const scip2::Response& r) {
    const bool scan_echo = r.echo.size() >= 13 && r.echo.compare(0, 13, md_, 0, 13) == 0;
    if (phase_ == Phase::streaming || phase_ == Phase::stream_ack) {
      if (scan_echo && r.status == "99") {
        phase_ = Phase::streaming;
        return on_scan(r);
      }
    }
    if (r.echo != expected_echo_) return false;
    switch (phase_) {
      case Phase::quit:
        met_deadline();
        command("PP", Phase::params);
        return true;
      case Phase::params: {
        if (r.status != "00") return false;
        const auto f = scip2::parse_fields(r);
        amin_ = field(f, "AMIN", 44);
        amax_ = field(f, "AMAX", 725);
        afrt_ = field(f, "AFRT", 384);
        ares_ = field(f, "ARES", 1024);
        dmin_ = field(f, "DMIN", 20);
        dmax_ = field(f, "DMAX", 5600);
        md_ = scip2::continuous_scan(amin_, amax_, params_.cluster, 0, 0);
        gd_ = scip2::get_scan(amin_, amax_, params_.cluster);
        met_deadline();
        command("BM", Phase::laser_on);
        return true;
      }
      case Phase::laser_on:
        met_deadline();
        if (r.status != "00" && r.status != "02") {
          fail(LinkStatus::error, "laser malfunction (BM status " + r.status + ")");
          return true;
        }
        mark_ready();
        if (params_.mode == ScanMode::continuous) {
          command(md_.substr(0, md_.size() - 1), Phase::stream_ack);
        } else {
          phase_ = Phase::polling;
          expected_echo_ = gd_.substr(0, gd_.size() - 1);
          start_ticker(params_.poll_period);
        }
        return true;
      case Phase::stream_ack:
        if (r.status != "00") return false;
        // Acknowledged; scans follow. Their silence is bounded by scan_timeout.
        expect_within(params_.scan_timeout, [this] { on_timeout(); });
        return true;
      case Phase::polling:
        awaiting_ = false;
        if (r.status != "00") {
          note_device_error();
          met_deadline();
          return true;
        }
        return on_scan(r);
      default: return false;
    }
  }

  bool on_scan(const scip2::Response& r) {
    const auto values = scip2::decode_scan(r, 3);
    if (!values) return false;
    note_message();
    timeouts_in_row_ = 0;
    LaserScan scan;
    const int cluster = std::max(1, params_.cluster);
    const double step_deg = 360.0 / ares_;
    // A cluster reports one value for `cluster` steps; its bearing is the middle of them.
    scan.angle_min_deg = (amin_ + (cluster - 1) / 2.0 - afrt_) * step_deg;
    scan.angle_increment_deg = step_deg * cluster;
    scan.device_timestamp_ms = values->timestamp_ms;
    scan.ranges_m.reserve(values->values.size());
    for (const auto v : values->values) {
      if (static_cast<int>(v) < dmin_ || static_cast<int>(v) > dmax_)
        scan.ranges_m.emplace_back(std::nullopt);
      else
        scan.ranges_m.emplace_back(static_cast<float>(v) / 1000.0F);
    }
    publish_scan(std::move(scan));
    if (phase_ == Phase::streaming)
      expect_within(params_.scan_timeout, [this] { on_timeout(); });
    else
      met_deadline();
    return true;
  }

  Scip2Params params_;
  scip2::Framer framer_;
  Phase phase_ = Phase::idle;
  std::string expected_echo_;
  std::string md_, gd_;
  bool awaiting_ = false;
  unsigned timeouts_in_row_ = 0;
  int amin_ = 44, amax_ = 725, afrt_ = 384, ares_ = 1024, dmin_ = 20, dmax_ = 5600;
};

}  // namespace

std::shared_ptr<LaserDriver> make_scip2_laser(const boost::asio::any_io_executor& executor, PortOpener opener,
                                              std::string port_label, Scip2Params params, LinkParams link) {
  return std::make_shared<Scip2Laser>(executor, std::move(opener), std::move(port_label), params, link);
}

}  // namespace minder::hw
