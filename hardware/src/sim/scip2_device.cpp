#include <algorithm>
#include <cctype>
#include <cmath>

#include <minder/hardware/codec/scip2.hpp>
#include <minder/hardware/sim/laser_devices.hpp>

namespace minder::hw::sim {
namespace {

constexpr int kFront = 384, kAres = 1024, kAmin = 44, kAmax = 725, kLastStep = 768;
constexpr std::uint32_t kDmin = 20, kDmax = 5600;
constexpr std::size_t kMaxLine = 64;

std::optional<int> number(const std::string& s, std::size_t at, std::size_t n) {
  if (s.size() < at + n) return std::nullopt;
  int v = 0;
  for (std::size_t i = at; i < at + n; ++i) {
    if (!std::isdigit(static_cast<unsigned char>(s[i]))) return std::nullopt;
    v = v * 10 + (s[i] - '0');
  }
  return v;
}

std::string status(const std::string& code) { return scip2::with_sum(code) + "\n"; }

std::string field(const std::string& name, const std::string& value) {
  // URG-04LX style: the sum covers the text before ';'.
  const std::string text = name + ":" + value;
  return text + ";" + scip2::checksum(text) + "\n";
}

}  // namespace

RangeHook wall_at(double range_m) {
  return [range_m](double) { return std::optional<double>(range_m); };
}

void Scip2Device::on_replug() {
  // The URG is powered over USB: pulling the cable reboots it with the laser off.
  stream_.reset();
  state_.laser_on = false;
  state_.streaming = false;
  line_.clear();
}

void Scip2Device::receive(ByteView in, SimTime now, Bytes& out) {
  std::string reply;
  for (const std::uint8_t b : in) {
    if (b == '\n' || b == '\r') {
      if (!line_.empty()) command(line_, now, reply);
      line_.clear();
    } else if (line_.size() < 2 * kMaxLine) {
      line_.push_back(static_cast<char>(b));
    }
  }
  out.insert(out.end(), reply.begin(), reply.end());
}

std::string Scip2Device::scan_data(int start, int end, int cluster, int chars, SimTime now) {
  const auto ts = static_cast<std::uint32_t>(std::chrono::duration_cast<std::chrono::milliseconds>(now).count() &
                                             0xFFFFFF);
  std::string text = scip2::with_sum(scip2::encode(ts, 4)) + "\n";
  std::string data;
  const int k = std::max(1, cluster);
  for (int s = start; s <= end; s += k) {
    std::uint32_t best = 0;
    for (int j = s; j < std::min(s + k, end + 1); ++j) {
      const double bearing = (j - kFront) * 360.0 / kAres;
      std::uint32_t mm = 0;  // error code: no echo
      if (j >= kAmin && j <= kAmax) {
        if (const auto r = params_.range ? params_.range(bearing) : std::nullopt) {
          const double v = std::round(*r * 1000.0);
          if (v >= kDmin && v <= kDmax) mm = static_cast<std::uint32_t>(v);
        }
      }
      // A cluster reports the nearest valid value of its steps.
      if (mm != 0 && (best == 0 || mm < best)) best = mm;
    }
    data += scip2::encode(std::min<std::uint32_t>(best, chars == 2 ? 4095 : 262143), chars);
  }
  for (std::size_t i = 0; i < data.size(); i += kMaxLine) text += scip2::with_sum(data.substr(i, kMaxLine)) + "\n";
  ++state_.scans_sent;
  return text + "\n";
}

void Scip2Device::command(const std::string& line, SimTime now, std::string& out) {
  ++state_.commands;
  const std::string echo = line + "\n";
  const std::string cmd = line.substr(0, 2);
  if (line.size() > kMaxLine) {
    ++state_.bad_commands;
    out += echo + status("0G") + "\n";
    return;
  }
  if (line == "QT") {
    stream_.reset();
    state_.streaming = false;
    state_.laser_on = false;
    out += echo + status("00") + "\n";
  } else if (line == "BM") {
    out += echo + status(state_.laser_on ? "02" : "00") + "\n";
    state_.laser_on = true;
  } else if (line == "RS") {
    on_replug();
    out += echo + status("00") + "\n";
  } else if (line == "VV") {
    out += echo + status("00") + field("VEND", "Hokuyo Automatic Co.,Ltd.") + field("PROD", "SOKUIKI Sensor URG-04LX") +
           field("FIRM", "3.4.03(minder-sim)") + field("PROT", "SCIP 2.0") + field("SERI", "H0000000") + "\n";
  } else if (line == "PP") {
    out += echo + status("00") + field("MODL", "URG-04LX(Hokuyo Automatic Co.,Ltd.)") + field("DMIN", "20") +
           field("DMAX", "5600") + field("ARES", "1024") + field("AMIN", "44") + field("AMAX", "725") +
           field("AFRT", "384") + field("SCAN", "600") + "\n";
  } else if (line == "II") {
    out += echo + status("00") + field("MODL", "URG-04LX") + field("LASR", state_.laser_on ? "ON" : "OFF") +
           field("SCSP", "600") + field("MESM", state_.streaming ? "MEASURING" : "IDLE") + field("SBPS", "19200[bps]") +
           field("TIME", scip2::encode(static_cast<std::uint32_t>(now.count() / 1000000) & 0xFFFFFF, 4)) +
           field("STAT", "Stable") + "\n";
  } else if (cmd == "SS") {
    const auto rate = number(line, 2, 6);
    out += echo + status(!rate ? "01" : (*rate == 19200 || *rate == 57600 || *rate == 115200) ? "00" : "04") + "\n";
  } else if (cmd == "GD" || cmd == "GS" || cmd == "MD" || cmd == "MS") {
    const bool continuous = cmd[0] == 'M';
    const auto start = number(line, 2, 4), end = number(line, 6, 4), cluster = number(line, 10, 2);
    const std::size_t want = continuous ? 15 : 12;
    std::string code = "00";
    std::optional<int> interval, scans;
    if (continuous) {
      interval = number(line, 12, 1);
      scans = number(line, 13, 2);
    }
    if (!start) code = "01";
    else if (!end) code = "02";
    else if (!cluster) code = "03";
    else if (*end > kLastStep) code = "04";
    else if (*end < *start) code = "05";
    else if (continuous && !interval) code = "06";
    else if (continuous && !scans) code = "07";
    else if (line.size() != want) code = "0C";
    else if (!continuous && !state_.laser_on) code = "10";
    if (code != "00") {
      ++state_.bad_commands;
      out += echo + status(code) + "\n";
      return;
    }
    const int chars = cmd[1] == 'D' ? 3 : 2;
    if (!continuous) {
      out += echo + status("00") + scan_data(*start, *end, *cluster, chars, now);
      return;
    }
    // MD turns the laser on by itself; acknowledged now, scans follow every scan period.
    state_.laser_on = true;
    state_.streaming = true;
    out += echo + status("00") + "\n";
    Stream s;
    s.prefix = line.substr(0, 13);
    s.start = *start;
    s.end = *end;
    s.cluster = *cluster;
    s.chars = chars;
    s.interval = *interval;
    s.endless = *scans == 0;
    s.remaining = *scans;
    s.next = now + params_.scan_period;
    stream_ = s;
  } else {
    ++state_.bad_commands;
    out += echo + status("0E") + "\n";
  }
}

void Scip2Device::advance(SimTime now, Bytes& out) {
  if (!stream_ || now < stream_->next) return;
  auto& s = *stream_;
  s.next = now + params_.scan_period * (s.interval + 1);
  if (!s.endless) --s.remaining;
  char count[12];
  std::snprintf(count, sizeof count, "%02d", s.endless ? 0 : s.remaining);
  const std::string text = s.prefix + count + "\n" + status("99") + scan_data(s.start, s.end, s.cluster, s.chars, now);
  out.insert(out.end(), text.begin(), text.end());
  if (!s.endless && s.remaining <= 0) {
    stream_.reset();
    state_.streaming = false;
  }
}

}  // namespace minder::hw::sim
