#include <minder/server/control/control_config.hpp>

#include <minder/server/config_error.hpp>

#include <functional>
#include <map>
#include <string>

namespace minder::server {
namespace {

using nlohmann::json;

// A section read against a table of setters: every key must be known, every value the right
// type and within range (the schema validator checks the same; this keeps the parser safe to call
// on its own, e.g. from minder-eval).
struct Field {
  double lo, hi;
  std::function<void(double)> set;
};

void read_numbers(const json& section, const std::string& path, const std::map<std::string, Field>& fields,
                  const std::map<std::string, std::function<void(const json&, const std::string&)>>& others = {}) {
  if (!section.is_object()) throw ConfigError(path, "must be an object");
  for (const auto& [key, value] : section.items()) {
    const std::string dotted = path + "." + key;
    if (const auto o = others.find(key); o != others.end()) {
      o->second(value, dotted);
      continue;
    }
    const auto f = fields.find(key);
    if (f == fields.end()) throw ConfigError(dotted, "unknown key");
    if (!value.is_number()) throw ConfigError(dotted, "must be a number");
    const double x = value.get<double>();
    if (x < f->second.lo || x > f->second.hi)
      throw ConfigError(dotted, "must be between " + std::to_string(f->second.lo) + " and " + std::to_string(f->second.hi));
    f->second.set(x);
  }
}

std::function<void(double)> to(double& out) {
  return [&out](double x) { out = x; };
}
std::function<void(double)> to_ms(std::chrono::milliseconds& out) {
  return [&out](double x) { out = std::chrono::milliseconds(static_cast<long long>(x)); };
}

}  // namespace

ControlParams parse_control_config(const json& control, ControlParams base) {
  ControlParams p = std::move(base);
  auto& c = p.controller;
  auto& o = p.obstacles;
  const std::map<std::string, Field> pd{
      {"pan_kp", {0, 50, to(c.pan_kp)}},
      {"pan_kd", {0, 10, to(c.pan_kd)}},
      {"tilt_kp", {0, 50, to(c.tilt_kp)}},
      {"tilt_kd", {0, 10, to(c.tilt_kd)}},
      {"dead_band_deg", {0, 30, to(c.dead_band_deg)}},
      {"dead_band_exit_deg", {0, 45, to(c.dead_band_exit_deg)}},
      {"body_kp", {0, 20, to(c.body_kp)}},
      {"body_dead_band_deg", {0, 45, to(c.body_dead_band_deg)}},
      {"max_turn_dps", {0, 360, to(c.max_turn_dps)}},
      {"distance_dead_band_cm", {0, 100, to(c.distance_dead_band_cm)}},
      {"speed_gain_per_cm", {0, 1, to(c.speed_gain_per_cm)}},
      {"max_speed", {0, 1, to(c.max_speed)}},
      {"max_linear_accel", {0, 100, to(c.max_linear_accel)}},
      {"max_angular_accel_dps2", {0, 10000, to(c.max_angular_accel_dps2)}},
  };
  const std::map<std::string, Field> paper{
      {"tilt_dps", {0, 50, to(c.paper_tilt_dps)}},
      {"turn_speed", {0, 1, to(c.paper_turn_speed)}},
      {"drive_speed", {0, 1, to(c.paper_drive_speed)}},
  };
  double stop_cm = o.stop_m * 100.0, slow_cm = o.slow_m * 100.0;
  const std::map<std::string, Field> obstacles{
      {"stop_cm", {5, 300, to(stop_cm)}},
      {"slow_cm", {5, 600, to(slow_cm)}},
      {"cone_half_deg", {0, 180, to(o.cone_half_deg)}},
      {"steer_dps", {0, 180, to(o.steer_dps)}},
  };
  const std::map<std::string, Field> top{
      {"target_distance_cm", {30, 300, to(c.target_distance_cm)}},
      {"hfov_deg", {1, 179, to(c.hfov_deg)}},
      {"vfov_deg", {1, 179, to(c.vfov_deg)}},
      {"full_scale_mps", {0.01, 10, to(c.full_scale_mps)}},
      {"wheel_base_m", {0.05, 2, to(c.wheel_base_m)}},
      {"stall_timeout_ms", {50, 10000, to_ms(p.stall_timeout)}},
      {"laser_stale_ms", {50, 10000, to_ms(p.laser_stale)}},
      {"max_manual_duration_ms", {100, 60000, to_ms(p.max_manual_duration)}},
      {"lost_timeout_s", {0, 120, to(p.states.lost_timeout_s)}},
      {"search_pan_dps", {0, 80, to(p.search_pan_dps)}},
  };
  const auto string_of = [](const json& v, const std::string& key) {
    if (!v.is_string()) throw ConfigError(key, "must be a string");
    return v.get<std::string>();
  };
  read_numbers(control, "control", top,
               {{"mode",
                 [&](const json& v, const std::string& key) {
                   const auto m = control_mode_from_string(string_of(v, key));
                   if (!m) throw ConfigError(key, "must be auto, manual or stopped");
                   p.mode = *m;
                 }},
                {"method",
                 [&](const json& v, const std::string& key) {
                   c.method = string_of(v, key);
                   if (c.method != "default" && c.method != "paper") throw ConfigError(key, "must be default or paper");
                 }},
                {"follow_nearest",
                 [&](const json& v, const std::string& key) {
                   if (!v.is_boolean()) throw ConfigError(key, "must be true or false");
                   p.follow_nearest = v.get<bool>();
                 }},
                {"pd", [&](const json& v, const std::string& key) { read_numbers(v, key, pd); }},
                {"paper", [&](const json& v, const std::string& key) { read_numbers(v, key, paper); }},
                {"obstacles", [&](const json& v, const std::string& key) { read_numbers(v, key, obstacles); }}});
  if (c.dead_band_exit_deg < c.dead_band_deg)
    throw ConfigError("control.pd.dead_band_exit_deg", "must be >= control.pd.dead_band_deg");
  if (slow_cm <= stop_cm) throw ConfigError("control.obstacles.slow_cm", "must be > control.obstacles.stop_cm");
  o.stop_m = stop_cm / 100.0, o.slow_m = slow_cm / 100.0;
  return p;
}

}  // namespace minder::server
