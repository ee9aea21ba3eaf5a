#include <minder/server/control/control_config.hpp>

#include <minder/server/config/section_reader.hpp>

namespace minder::server {

ControlParams parse_control_config(const nlohmann::json& control, ControlParams base) {
  ControlParams p = std::move(base);
  auto& c = p.controller;
  auto& o = p.obstacles;
  double stop_cm = o.stop_m * 100.0, slow_cm = o.slow_m * 100.0;
  SectionReader r(control, "control");
  r.choice("mode", p.mode, control_mode_from_string, "auto, manual, stopped");
  r.one_of("method", c.method, {"default", "paper"});
  r.boolean("follow_nearest", p.follow_nearest);
  r.boolean("follow_person", p.follow_person);
  r.number("target_distance_cm", c.target_distance_cm, 30, 300);
  r.number("hfov_deg", c.hfov_deg, 1, 179);
  r.number("vfov_deg", c.vfov_deg, 1, 179);
  r.number("full_scale_mps", c.full_scale_mps, 0.01, 10);
  r.number("wheel_base_m", c.wheel_base_m, 0.05, 2);
  r.millis("stall_timeout_ms", p.stall_timeout, 50, 10000);
  r.millis("laser_stale_ms", p.laser_stale, 50, 10000);
  r.millis("max_manual_duration_ms", p.max_manual_duration, 100, 60000);
  r.number("lost_timeout_s", p.states.lost_timeout_s, 0, 120);
  r.number("search_pan_dps", p.search_pan_dps, 0, 80);
  r.section("target", [&](SectionReader& tg) {
    tg.integer("max_dissent", p.target.max_dissent, 1, 100);
    tg.integer("reconfirm_votes", p.target.reconfirm_votes, 1, 100);
    tg.number("crossing_widths", p.target.crossing_widths, 0, 100);
    tg.number("max_box_jump", p.target.max_box_jump, 0, 100);
    tg.number("acquire_look_s", p.target.acquire_look_s, 0, 60);
    tg.number("acquire_pan_dps", p.acquire_pan_dps, 0, 80);
  });
  r.section("pd", [&](SectionReader& pd) {
    pd.number("pan_kp", c.pan_kp, 0, 50);
    pd.number("pan_kd", c.pan_kd, 0, 10);
    pd.number("tilt_kp", c.tilt_kp, 0, 50);
    pd.number("tilt_kd", c.tilt_kd, 0, 10);
    pd.number("dead_band_deg", c.dead_band_deg, 0, 30);
    pd.number("dead_band_exit_deg", c.dead_band_exit_deg, 0, 45);
    pd.number("target_filter_s", c.target_filter_s, 0, 2);
    pd.number("min_pan_dps", c.min_pan_dps, 0, 30);
    pd.number("min_tilt_dps", c.min_tilt_dps, 0, 30);
    pd.number("reverse_dwell_s", c.reverse_dwell_s, 0, 5);
    pd.number("body_kp", c.body_kp, 0, 20);
    pd.number("body_dead_band_deg", c.body_dead_band_deg, 0, 45);
    pd.number("max_turn_dps", c.max_turn_dps, 0, 360);
    pd.number("distance_dead_band_cm", c.distance_dead_band_cm, 0, 100);
    pd.number("speed_gain_per_cm", c.speed_gain_per_cm, 0, 1);
    pd.number("max_speed", c.max_speed, 0, 1);
    pd.number("max_linear_accel", c.max_linear_accel, 0, 100);
    pd.number("max_angular_accel_dps2", c.max_angular_accel_dps2, 0, 10000);
  });
  r.section("paper", [&](SectionReader& paper) {
    paper.number("tilt_dps", c.paper_tilt_dps, 0, 50);
    paper.number("turn_speed", c.paper_turn_speed, 0, 1);
    paper.number("drive_speed", c.paper_drive_speed, 0, 1);
  });
  r.section("obstacles", [&](SectionReader& ob) {
    ob.number("stop_cm", stop_cm, 5, 300);
    ob.number("slow_cm", slow_cm, 5, 600);
    ob.number("cone_half_deg", o.cone_half_deg, 0, 180);
    ob.number("steer_dps", o.steer_dps, 0, 180);
  });
  r.finish();
  if (c.dead_band_exit_deg < c.dead_band_deg)
    throw ConfigError("control.pd.dead_band_exit_deg", "must be >= control.pd.dead_band_deg");
  if (slow_cm <= stop_cm) throw ConfigError("control.obstacles.slow_cm", "must be > control.obstacles.stop_cm");
  o.stop_m = stop_cm / 100.0, o.slow_m = slow_cm / 100.0;
  return p;
}

}  // namespace minder::server
