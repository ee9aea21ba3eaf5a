#include <minder/server/config/section_reader.hpp>
#include <minder/server/device_config.hpp>

#include <chrono>
#include <cstdint>
#include <string>

namespace minder::server {
namespace {

using nlohmann::json;

constexpr auto kNullIsAbsent = SectionReader::Nulls::absent;  // "ptz": null = no PTZ; "baud": null = default

void read_baud(SectionReader& r, unsigned& baud) { r.integer("baud", baud); }

void read_mode(SectionReader& r, hw::ScanMode& mode) {
  std::string m = mode == hw::ScanMode::continuous ? "continuous" : "on_demand";
  r.one_of("mode", m);
  mode = m == "continuous" ? hw::ScanMode::continuous : hw::ScanMode::on_demand;
}

// "port" is the serial device under transport serial and the camera's port number over IP.
void read_ptz_port(SectionReader& r, hw::PtzConfig& c) {
  const nlohmann::json* v = r.find("port");
  if (!v) return;
  if (c.transport == hw::PtzTransport::serial) {
    if (!v->is_string()) r.fail("port", "must be a device path for transport serial");
    r.string("port", c.port);
    return;
  }
  if (!v->is_number_integer()) r.fail("port", std::string("must be a port number for transport ") + hw::to_string(c.transport));
  r.integer("port", c.net_port);
}

hw::PtzConfig read_ptz(SectionReader& r) {
  hw::PtzConfig c;
  r.one_of("driver", c.driver);
  std::string transport = hw::to_string(c.transport);
  r.one_of("transport", transport);
  c.transport = *hw::ptz_transport_from_string(transport);
  const bool network = c.transport != hw::PtzTransport::serial;
  read_ptz_port(r, c);
  if (network && r.has("baud")) r.fail("baud", "only for transport serial");
  read_baud(r, c.baud);
  if (!network && r.has("host")) r.fail("host", "only for transport udp or tcp");
  r.string("host", c.host);
  if (network && c.driver == "visca" && c.host.empty()) r.fail("host", "is required for transport " + transport);
  r.integer("address", c.visca.address);
  if (network && c.visca.address != 1) r.fail("address", "must be 1 over " + transport + ": a network camera's address is fixed");
  std::string model = hw::to_string(c.visca.model);
  r.one_of("model", model);
  c.visca.model = *hw::ptz_model_from_string(model);
  r.millis("reply_timeout_ms", c.visca.reply_timeout);
  r.millis("poll_period_ms", c.visca.poll_period);
  r.millis("retransmit_ms", c.ip.retransmit_timeout);
  r.integer("max_retransmits", c.ip.max_retransmits);
  if (c.transport == hw::PtzTransport::udp &&
      c.ip.retransmit_timeout * (c.ip.max_retransmits + 1) >= c.visca.reply_timeout)
    r.fail("retransmit_ms", "(max_retransmits + 1) × retransmit_ms must stay below reply_timeout_ms");
  // A TCP connect gets as long as one reply would.
  c.ip.connect_timeout = c.visca.reply_timeout;
  return c;
}

hw::LaserConfig read_laser(SectionReader& r) {
  hw::LaserConfig c;
  r.one_of("driver", c.driver);
  r.one_of("sim_protocol", c.sim_protocol);
  r.string("port", c.port);
  if (c.driver == "lms200" || (c.driver == "sim" && c.sim_protocol == "lms200")) c.baud = 9600;  // power-up rate
  read_baud(r, c.baud);
  read_mode(r, c.scip2.mode);
  c.lms200.mode = c.scip2.mode;
  r.millis("poll_period_ms", c.scip2.poll_period);
  c.lms200.poll_period = c.scip2.poll_period;
  r.millis("reply_timeout_ms", c.scip2.reply_timeout);
  c.lms200.reply_timeout = c.scip2.reply_timeout;
  r.millis("scan_timeout_ms", c.scip2.scan_timeout);
  c.lms200.scan_timeout = c.scip2.scan_timeout;
  r.integer("cluster", c.scip2.cluster);
  r.integer("angle_deg", c.lms200.angle_deg);
  if (c.lms200.angle_deg != 100 && c.lms200.angle_deg != 180) r.fail("angle_deg", "must be 100 or 180");
  r.integer("resolution_centideg", c.lms200.resolution_centideg);
  const auto res = c.lms200.resolution_centideg;
  if (res != 25 && res != 50 && res != 100) r.fail("resolution_centideg", "must be 25, 50 or 100");
  if (res == 25 && c.lms200.angle_deg != 100)
    r.fail("resolution_centideg", "0.25° needs angle_deg 100");
  return c;
}

void read_wheel(SectionReader& r, hw::servo::WheelCalibration& w) {
  r.number("neutral_us", w.neutral_us);
  r.number("range_us", w.range_us);
  r.boolean("reversed", w.reversed);
}

hw::MotorsConfig read_motors(SectionReader& r) {
  hw::MotorsConfig c;
  auto& m = c.motors;
  r.one_of("driver", c.driver);
  std::string protocol = c.driver == "minissc" ? "minissc" : "pololu";
  r.one_of("protocol", protocol);
  if (c.driver != "sim" && protocol != c.driver) r.fail("protocol", "contradicts driver " + c.driver);
  m.protocol = protocol == "pololu" ? hw::servo::Protocol::pololu : hw::servo::Protocol::minissc;
  r.string("port", c.port);
  read_baud(r, c.baud);
  r.integer("left_channel", m.left_channel);
  r.integer("right_channel", m.right_channel);
  if (m.left_channel == m.right_channel) r.fail("right_channel", "must differ from left_channel");
  r.section("left", [&](SectionReader& w) { read_wheel(w, m.left); });
  r.section("right", [&](SectionReader& w) { read_wheel(w, m.right); });
  r.number("max_acceleration", m.max_acceleration);
  r.millis("watchdog_ms", m.watchdog);
  r.millis("frame_period_ms", m.frame_period);
  r.millis("refresh_period_ms", m.refresh_period);
  r.number("minissc_us_per_step", m.minissc_us_per_step);
  return c;
}

hw::SonarConfig read_sonar(SectionReader& r) {
  hw::SonarConfig c;
  auto& p = c.rflex;
  r.one_of("driver", c.driver);
  r.string("port", c.port);
  read_baud(r, c.baud);
  r.number("counts_per_m", p.counts_per_m);
  r.integer("first_raw_index", p.first_raw_index);
  r.number("first_bearing_deg", p.geometry.first_bearing_deg);
  r.number("spacing_deg", p.geometry.spacing_deg);
  r.number("beam_half_width_deg", p.geometry.beam_half_width_deg);
  r.number("min_range_m", p.geometry.min_range_m);
  r.number("max_range_m", p.geometry.max_range_m);
  if (p.geometry.max_range_m <= p.geometry.min_range_m) r.fail("max_range_m", "must exceed min_range_m");
  r.millis("report_timeout_ms", p.report_timeout);
  return c;
}

void read_link(SectionReader& r, hw::LinkParams& l) {
  r.millis("backoff_initial_ms", l.backoff_initial);
  r.millis("backoff_max_ms", l.backoff_max);
  r.millis("stop_flush_timeout_ms", l.stop_flush_timeout);
  if (l.backoff_max < l.backoff_initial) r.fail("backoff_max_ms", "must be ≥ backoff_initial_ms");
}

std::optional<std::int64_t> unix_ms(const std::optional<std::chrono::system_clock::time_point>& t) {
  if (!t) return std::nullopt;
  return std::chrono::duration_cast<std::chrono::milliseconds>(t->time_since_epoch()).count();
}

template <class T>
json or_null(const std::optional<T>& v) {
  return v ? json(*v) : json(nullptr);
}

}  // namespace

hw::DevicesConfig devices_config_from_json(const json& section) {
  SectionReader r(section, "devices", kNullIsAbsent);
  hw::DevicesConfig c;
  r.section("ptz", [&](SectionReader& s) { c.ptz = read_ptz(s); });
  r.section("laser", [&](SectionReader& s) { c.laser = read_laser(s); });
  r.section("motors", [&](SectionReader& s) { c.motors = read_motors(s); });
  r.section("sonar", [&](SectionReader& s) { c.sonar = read_sonar(s); });
  r.section("link", [&](SectionReader& s) { read_link(s, c.link); });
  r.finish();
  return c;
}

json to_json(const hw::LinkState& s) {
  const auto& k = s.counters;
  return {{"name", s.name},
          {"driver", s.driver},
          {"port", s.port},
          {"status", hw::to_string(s.status)},
          {"reason", s.reason},
          {"last_message_unix_ms", or_null(unix_ms(s.last_message))},
          {"counters",
           {{"bytes_in", k.bytes_in},
            {"bytes_out", k.bytes_out},
            {"messages_in", k.messages_in},
            {"messages_out", k.messages_out},
            {"discarded_bytes", k.discarded_bytes},
            {"timeouts", k.timeouts},
            {"errors", k.errors},
            {"reconnects", k.reconnects},
            {"dropped_out", k.dropped_out},
            {"device_errors", k.device_errors}}}};
}

json to_json(const hw::PtzStatus& s) {
  return {{"model", hw::to_string(s.model)},
          {"pan_tilt", s.pan_tilt},
          {"pan_deg", or_null(s.pan_deg)},
          {"tilt_deg", or_null(s.tilt_deg)},
          {"zoom", or_null(s.zoom)},
          {"zoom_raw", or_null(s.zoom_raw)},
          {"drive_pan_dps", s.drive_pan_dps},
          {"drive_tilt_dps", s.drive_tilt_dps},
          {"moving", s.moving},
          {"busy_sockets", s.busy_sockets},
          {"last_device_error", s.last_device_error},
          {"updated_unix_ms", or_null(unix_ms(s.updated))}};
}

json to_json(const hw::LaserStatus& s) {
  json scan = nullptr;
  if (const auto& l = s.last_scan) {
    scan = {{"count", l->count},
            {"valid", l->valid},
            {"angle_min_deg", l->angle_min_deg},
            {"angle_max_deg", l->angle_max_deg},
            {"nearest_m", or_null(l->nearest_m)},
            {"nearest_bearing_deg", or_null(l->nearest_bearing_deg)},
            {"stamp_unix_ms", or_null(unix_ms(l->stamp))}};
  }
  return {{"scans", s.scans},
          {"last_scan", scan},
          {"target_bearing_deg", or_null(s.target_bearing_deg)},
          {"target_distance_m", or_null(s.target_distance_m)}};
}

json to_json(const hw::WheelCommands& c) {
  return {{"target_left", c.target_left},
          {"target_right", c.target_right},
          {"left", c.left},
          {"right", c.right},
          {"left_pulse_us", c.left_pulse_us},
          {"right_pulse_us", c.right_pulse_us},
          {"watchdog_tripped", c.watchdog_tripped},
          {"watchdog_trips", c.watchdog_trips},
          {"last_command_unix_ms", or_null(unix_ms(c.last_command))}};
}

json to_json(const hw::SonarSectors& s) {
  json sectors = json::array();
  for (std::size_t k = 0; k < hw::kSectorCount; ++k)
    sectors.push_back({{"bearing_deg", hw::SonarSectors::sector_bearing_deg(k)}, {"nearest_m", or_null(s.nearest_m[k])}});
  json ranges = json::array();
  for (const auto& r : s.ranges_m) ranges.push_back(or_null(r));
  return {{"sector_width_deg", hw::kSectorWidthDeg},
          {"sectors", sectors},
          {"ranges_m", ranges},
          {"stamp_unix_ms", unix_ms(s.stamp).value_or(0)}};
}

json to_json(const hw::SafetyStatus& s) {
  return {{"safe_stops", s.safe_stops}, {"last_reason", s.last_reason}, {"stops_by_reason", s.stops_by_reason}};
}

json devices_to_json(const hw::Devices& devices) {
  json list = json::array();
  for (const auto& s : devices.link_states()) list.push_back(to_json(s));
  return {{"devices", list}, {"safety", to_json(devices.safety())}};
}

std::optional<json> device_to_json(const hw::Devices& devices, std::string_view name) {
  const auto link = devices.link_state(name);
  if (!link) return std::nullopt;
  json out = {{"link", to_json(*link)}};
  const std::string key(name);
  if (name == "ptz") {
    if (const auto s = devices.ptz()) out[key] = to_json(*s);
  } else if (name == "laser") {
    if (const auto s = devices.laser()) out[key] = to_json(*s);
  } else if (name == "motors") {
    if (const auto s = devices.wheels()) out[key] = to_json(*s);
  } else if (name == "sonar") {
    const auto s = devices.sonar();
    out[key] = s ? to_json(*s) : json(nullptr);
  }
  return out;
}

}  // namespace minder::server
