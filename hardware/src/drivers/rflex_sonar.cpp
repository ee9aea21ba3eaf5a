// rFLEX sonar driver: "sonar run" on connect, then reports stream in; each must arrive within
// report_timeout (re-sending "sonar run" once late, failing the link after max_timeouts).
// Reports may carry a subset of the sonars; the latest reading of each is kept.
#include <minder/hardware/sonar.hpp>

#include <minder/hardware/codec/rflex.hpp>

#include "link_engine.hpp"

namespace minder::hw {
namespace {

class RflexSonar final : public SonarDriver, public detail::LinkEngine {
 public:
  RflexSonar(const net::any_io_executor& ex, PortOpener opener, std::string port, RflexSonarParams p, LinkParams link)
      : LinkEngine(ex, std::move(opener), link, detail::link_identity("sonar", "rflex", std::move(port))), params_(p) {}

  std::optional<SonarSectors> sectors() const override {
    std::lock_guard lock(mu_);
    return sectors_;
  }

 private:
  void on_open() override { run_sonars(); }

  void on_down() override {
    framer_ = rflex::Framer{};
    reporting_ = false;
    timeouts_in_row_ = 0;
    ranges_ = {};
  }

  void on_stop() override { send(rflex::encode(rflex::sonar_run(false))); }

  void run_sonars() {
    send(rflex::encode(rflex::sonar_run(true)));
    expect_within(params_.report_timeout, [this] { on_timeout(); });
  }

  void on_timeout() {
    if (!reporting_) {
      fail(LinkStatus::error, "no sonar report from rFLEX");
      return;
    }
    if (++timeouts_in_row_ >= params_.max_timeouts) {
      fail(LinkStatus::error, "rFLEX stopped reporting sonar");
      return;
    }
    run_sonars();
  }

  void on_bytes(ByteView bytes) override {
    const auto before = framer_.discarded();
    for (const auto& packet : framer_.feed(bytes)) {
      if (packet.port != rflex::kPortSonar) {
        note_message();  // other rFLEX traffic (odometry, status) is valid, just not ours
        continue;
      }
      const auto report = rflex::parse_sonar_report(packet);
      if (!report) {
        note_discarded(packet.data.size() + 9);
        continue;
      }
      on_report(*report);
    }
    note_discarded(framer_.discarded() - before);
  }

  void on_report(const rflex::SonarReport& report) {
    note_message();
    timeouts_in_row_ = 0;
    if (!reporting_) {
      reporting_ = true;
      mark_ready();
    }
    for (const auto& s : report.readings) {
      if (s.sonar < params_.first_raw_index) continue;
      const unsigned i = s.sonar - params_.first_raw_index;
      if (i >= kSonarCount) continue;
      const double m = s.range / params_.counts_per_m;
      const auto& g = params_.geometry;
      ranges_[i] = m >= g.min_range_m && m <= g.max_range_m ? std::optional<double>(m) : std::nullopt;
    }
    SonarSectors out;
    out.ranges_m = ranges_;
    out.nearest_m = sonar_sectors(ranges_, params_.geometry);
    out.stamp = std::chrono::system_clock::now();
    {
      std::lock_guard lock(mu_);
      sectors_ = out;
    }
    expect_within(params_.report_timeout, [this] { on_timeout(); });
  }

  RflexSonarParams params_;
  rflex::Framer framer_;
  bool reporting_ = false;
  unsigned timeouts_in_row_ = 0;
  std::array<std::optional<double>, kSonarCount> ranges_{};
  mutable std::mutex mu_;
  std::optional<SonarSectors> sectors_;
};

}  // namespace

std::shared_ptr<SonarDriver> make_rflex_sonar(const boost::asio::any_io_executor& executor, PortOpener opener,
                                              std::string port_label, RflexSonarParams params, LinkParams link) {
  return std::make_shared<RflexSonar>(executor, std::move(opener), std::move(port_label), params, link);
}

}  // namespace minder::hw
