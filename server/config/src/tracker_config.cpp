#include <minder/server/config/tracker_config.hpp>

#include <minder/server/config/section_reader.hpp>

#include <fstream>
#include <limits>
#include <sstream>
#include <string>

namespace minder::server {
namespace {

namespace track = core::track;
using nlohmann::json;

std::optional<track::Estimator> estimator_from(const std::string& s) {
  if (s == "heaviest") return track::Estimator::heaviest;
  if (s == "weighted_mean") return track::Estimator::weighted_mean;
  return std::nullopt;
}

void read_cues(SectionReader& s, track::CueParams& c) {
  s.integer("grid", c.grid);
  s.integer("level_bins", c.level_bins);
  s.integer("edge_bins", c.edge_bins);
  s.number("roi_scale", c.roi_scale);
  if (256 % c.level_bins != 0) s.fail("level_bins", "must divide 256");
}

void read_pf(SectionReader& s, track::ParticleFilterParams& p) {
  s.integer("first_pass_particles", p.first_pass_particles);
  s.integer("local_pass_particles", p.local_pass_particles);
  s.integer("max_local_passes", p.max_local_passes);
  s.number("settle_px", p.settle_px);
  s.number("sigma", p.sigma);
  s.number("selection_threshold", p.selection_threshold);
  s.number("alpha", p.alpha);
  s.number("occlusion_alpha", p.occlusion_alpha);
  s.integer("motion_history", p.motion_history);
  s.number("position_noise", p.position_noise);
  s.number("scale_noise", p.scale_noise);
  s.number("local_shrink", p.local_shrink);
  s.boolean("constant_velocity", p.constant_velocity);
  s.number("velocity_smoothing", p.velocity_smoothing);
  s.choice("estimator", p.estimator, estimator_from);
  s.number("model_adapt", p.model_adapt);
  s.number("detection_adapt", p.detection_adapt);
  s.number("detection_gain", p.detection_gain);
  s.number("detection_size_gain", p.detection_size_gain);
  s.number("bridge_after_s", p.bridge_after_s);
  s.number("bridge_gain", p.bridge_gain);
  s.number("visible_similarity", p.visible_similarity);
  s.number("coast_damping", p.coast_damping);
  s.number("occlusion_max_step", p.occlusion_max_step);
  s.section("cues", [&](SectionReader& c) { read_cues(c, p.cues); });
}

void read_face_box(SectionReader& s, track::FaceBoxParams& p) {
  s.number("offset_x", p.offset_x);
  s.number("offset_y", p.offset_y);
  s.number("width", p.width);
  s.number("height", p.height);
}

void read_candidates(SectionReader& s, track::CandidateBirthParams& p) {
  s.boolean("enabled", p.enabled);
  s.integer("confirm_hits", p.confirm_hits);
  s.number("max_gap_s", p.max_gap_s);
  s.number("timeout_s", p.timeout_s);
}

void read_csrt(SectionReader& s, track::CorrelationParams& p) {
  s.number("detection_gain", p.detection_gain);
  s.number("detection_adapt", p.detection_adapt);
  s.number("velocity_smoothing", p.velocity_smoothing);
  s.number("retrain_below_iou", p.retrain_below_iou);
  s.number("edge_weight", p.edge_weight);
}

void read_camshift(SectionReader& s, track::CamshiftParams& p) {
  s.integer("hue_bins", p.hue_bins);
  s.integer("grey_bins", p.grey_bins);
  s.integer("min_saturation", p.min_saturation);
  s.integer("min_value", p.min_value);
  s.number("search_scale", p.search_scale);
  s.integer("max_iterations", p.max_iterations);
  s.number("epsilon_px", p.epsilon_px);
  s.number("min_skin_share", p.min_skin_share);
  s.number("min_grey_mass_ratio", p.min_grey_mass_ratio);
  s.number("detection_adapt", p.detection_adapt);
}

}  // namespace

track::TrackingStageParams parse_tracker_config(const json& tracker, track::TrackingStageParams base) {
  SectionReader s(tracker, "tracker");
  auto& t = base.tracker;
  s.choice("method", t.method, [](const std::string& m) { return track::tracker_method_from_string(m); });
  s.integer("seed", t.seed);
  s.integer("full_detect_interval", base.full_detect_interval);
  s.integer("region_detect_interval", base.region_detect_interval);
  s.boolean("full_detect_when_empty", base.full_detect_when_empty);
  s.integer("region_detect_max_tracks", base.region_detect_max_tracks);
  s.integer("working_width", base.working_width);
  s.integer("full_detect_slices", base.full_detect_slices);
  s.number("region_size_ratio", base.region_size_ratio);
  s.integer("region_detect_settled_interval", base.region_detect_settled_interval);
  if (base.region_size_ratio > 0.0 && base.region_size_ratio < 1.0) s.fail("region_size_ratio", "must be 0 or >= 1");
  s.choice("region_detector", base.region_detector,
           [](const std::string& m) -> std::optional<std::optional<core::DetectorMethod>> {
             if (m.empty()) return std::optional<core::DetectorMethod>{};
             if (const auto method = core::detector_method_from_string(m)) return method;
             return std::nullopt;
           });
  s.integer("confirm_hits", t.confirm_hits);
  s.boolean("confirm_verified", t.confirm_verified);
  s.number("tentative_timeout_s", t.tentative_timeout_s);
  s.number("lost_after_s", t.lost_after_s);
  s.number("max_unseen_s", t.max_unseen_s);
  s.number("max_undetected_s", t.max_undetected_s);
  s.number("min_detection_score", t.min_detection_score);
  s.number("gate_widths", t.gate_widths);
  s.number("max_speed_widths_per_s", t.max_speed_widths_per_s);
  s.number("appearance_weight", t.appearance_weight);
  s.number("birth_max_iou", t.birth_max_iou);
  s.number("occlusion_distance", t.occlusion_distance);
  s.number("search_scale", t.search_scale);
  s.section("candidates", [&](SectionReader& c) { read_candidates(c, t.candidates); });
  s.section("face_box", [&](SectionReader& f) { read_face_box(f, t.face_box); });
  s.section("follow_box", [&](SectionReader& f) { read_face_box(f, t.follow_box); });
  s.section("pf", [&](SectionReader& pf) { read_pf(pf, t.pf); });
  s.section("camshift", [&](SectionReader& c) { read_camshift(c, t.camshift); });
  s.section("csrt", [&](SectionReader& c) { read_csrt(c, t.csrt); });
  s.finish();
  if (t.max_unseen_s < t.lost_after_s) throw ConfigError("tracker.max_unseen_s", "must be >= tracker.lost_after_s");
  return base;
}

track::TrackingStageParams tracking_params_from(const std::string& text, const std::string& method,
                                                 const std::string& detector) {
  json section = json::object();
  if (!text.empty()) {
    std::string body = text;
    if (text.front() != '{') {
      std::ifstream in(text);
      if (!in) throw ConfigError("tracker", "cannot read " + text);
      std::stringstream ss;
      ss << in.rdbuf();
      body = ss.str();
    }
    try {
      section = json::parse(body);
    } catch (const json::exception& e) {
      throw ConfigError("tracker", std::string("not valid JSON: ") + e.what());
    }
  }
  if (!section.is_object()) throw ConfigError("tracker", "must be a JSON object");
  if (!method.empty()) section["method"] = method;
  track::TrackingStageParams p = parse_tracker_config(section);
  if (!detector.empty()) {
    const auto m = core::detector_method_from_string(detector);
    if (!m) throw ConfigError("detector.method", "unknown value '" + detector + "'");
    p.detector.method = *m;
  }
  return p;
}

}  // namespace minder::server
