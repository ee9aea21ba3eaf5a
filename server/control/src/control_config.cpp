#include <minder/server/control/control_config.hpp>

#include <minder/server/config/section_reader.hpp>

namespace minder::server {

ControlParams parse_control_config(const nlohmann::json& control) {
  ControlParams p;
  auto& c = p.controller;
  auto& o = p.obstacles;
  double stop_cm = o.stop_m * 100.0, slow_cm = o.slow_m * 100.0;
  double body_half_cm = o.body_half_m * 100.0, pass_clear_cm = o.pass_clear_m * 100.0;
  SectionReader r(control, "control");
  r.choice("mode", p.mode, control_mode_from_string);
  r.one_of("method", c.method);
  r.boolean("follow_nearest", p.follow_nearest);
  r.boolean("follow_person", p.follow_person);
  r.number("target_distance_cm", c.target_distance_cm);
  r.number("hfov_deg", c.hfov_deg);
  r.number("vfov_deg", c.vfov_deg);
  r.number("full_scale_mps", c.full_scale_mps);
  r.number("wheel_base_m", c.wheel_base_m);
  r.millis("stall_timeout_ms", p.stall_timeout);
  r.millis("laser_stale_ms", p.laser_stale);
  r.millis("max_manual_duration_ms", p.max_manual_duration);
  r.number("lost_timeout_s", p.states.lost_timeout_s);
  r.number("search_pan_dps", p.search_pan_dps);
  r.section("target", [&](SectionReader& tg) {
    tg.integer("max_dissent", p.target.max_dissent);
    tg.integer("reconfirm_votes", p.target.reconfirm_votes);
    tg.number("crossing_widths", p.target.crossing_widths);
    tg.number("max_box_jump", p.target.max_box_jump);
    tg.number("acquire_look_s", p.target.acquire_look_s);
    tg.number("acquire_pan_dps", p.acquire_pan_dps);
  });
  r.section("pd", [&](SectionReader& pd) {
    pd.number("pan_kp", c.pan_kp);
    pd.number("pan_kd", c.pan_kd);
    pd.number("tilt_kp", c.tilt_kp);
    pd.number("tilt_kd", c.tilt_kd);
    pd.number("dead_band_deg", c.dead_band_deg);
    pd.number("dead_band_exit_deg", c.dead_band_exit_deg);
    pd.number("target_filter_s", c.target_filter_s);
    pd.number("min_pan_dps", c.min_pan_dps);
    pd.number("min_tilt_dps", c.min_tilt_dps);
    pd.number("reverse_dwell_s", c.reverse_dwell_s);
    pd.number("body_kp", c.body_kp);
    pd.number("body_dead_band_deg", c.body_dead_band_deg);
    pd.number("max_turn_dps", c.max_turn_dps);
    pd.number("distance_dead_band_cm", c.distance_dead_band_cm);
    pd.number("speed_gain_per_cm", c.speed_gain_per_cm);
    pd.number("max_speed", c.max_speed);
    pd.number("max_linear_accel", c.max_linear_accel);
    pd.number("max_angular_accel_dps2", c.max_angular_accel_dps2);
  });
  r.section("paper", [&](SectionReader& paper) {
    paper.number("tilt_dps", c.paper_tilt_dps);
    paper.number("turn_speed", c.paper_turn_speed);
    paper.number("drive_speed", c.paper_drive_speed);
  });
  r.section("obstacles", [&](SectionReader& ob) {
    ob.number("stop_cm", stop_cm);
    ob.number("slow_cm", slow_cm);
    ob.number("cone_half_deg", o.cone_half_deg);
    ob.number("steer_dps", o.steer_dps);
    ob.number("body_half_cm", body_half_cm);
    ob.number("pass_clear_cm", pass_clear_cm);
  });
  r.finish();
  if (c.dead_band_exit_deg < c.dead_band_deg)
    throw ConfigError("control.pd.dead_band_exit_deg", "must be >= control.pd.dead_band_deg");
  if (slow_cm <= stop_cm) throw ConfigError("control.obstacles.slow_cm", "must be > control.obstacles.stop_cm");
  o.stop_m = stop_cm / 100.0, o.slow_m = slow_cm / 100.0;
  o.body_half_m = body_half_cm / 100.0, o.pass_clear_m = pass_clear_cm / 100.0;
  return p;
}

}  // namespace minder::server
