#include <minder/server/config/attention_config.hpp>
#include <minder/server/config/section_reader.hpp>

#include <minder/core/source/frame_source.hpp>

#include <algorithm>
#include <array>
#include <optional>
#include <stdexcept>
#include <string>

namespace minder::server {
namespace {

using nlohmann::json;
namespace at = core::attention;

std::optional<at::LandmarkMethod> landmark_method_from(const std::string& m) {
  if (m == "dlib") return at::LandmarkMethod::dlib;
  if (m == "lbf") return at::LandmarkMethod::lbf;
  return std::nullopt;
}

void read_landmarks(SectionReader& r, at::LandmarkParams& p) {
  r.choice("method", p.method, landmark_method_from);
  r.string("dlib_model", p.dlib_model);
  r.integer("dlib_cascades", p.dlib_cascades);
  r.nullable_string("lbf_model", p.lbf_model);
  r.number("box_scale", p.box_scale);
  r.number("box_shift", p.box_shift);
  if (p.method == at::LandmarkMethod::lbf && p.lbf_model.empty())
    r.fail("lbf_model", "is required when method is lbf");
}

void read_camera(SectionReader& r, std::optional<at::CameraIntrinsics>& out) {
  std::array<std::optional<double>, 4> v;
  r.optional_number("fx", v[0]);
  r.optional_number("fy", v[1]);
  r.optional_number("cx", v[2]);
  r.optional_number("cy", v[3]);
  const auto given = std::count_if(v.begin(), v.end(), [](const auto& x) { return x.has_value(); });
  if (given == 0) {
    out.reset();
    return;
  }
  if (given != 4) throw ConfigError(r.path(), "give all of fx, fy, cx, cy or none");
  out = at::CameraIntrinsics{*v[0], *v[1], *v[2], *v[3]};
}

void read_objects(SectionReader& r, AttentionConfig& c) {
  at::AttentionStageParams& s = c.stage;
  r.boolean("detect", s.detect_objects);
  r.nullable_string("scene_source", c.scene_source);
  r.integer("detect_every", s.detect_every);
  r.number("scene_hfov_deg", c.scene_hfov_deg);
  r.integer("sobel_ksize", s.objects.sobel_ksize);
  r.integer("morph_size", s.objects.morph_size);
  r.integer("dilate_iterations", s.objects.dilate_iterations);
  r.integer("erode_iterations", s.objects.erode_iterations);
  r.number("edge_threshold", s.objects.edge_threshold);
  r.number("min_area", s.objects.min_area);
  r.number("max_area_fraction", s.objects.max_area_fraction);
  // Two detectors writing the one list of detected objects would replace each other's boxes.
  if (s.detect_objects && !c.scene_source.empty())
    r.fail("scene_source", "set detect to false when a scene source feeds the objects");
  if (!c.scene_source.empty()) {
    try {
      (void)core::parse_source_spec(c.scene_source);
    } catch (const std::invalid_argument& e) {
      r.fail("scene_source", e.what());
    }
  }
}

}  // namespace

at::AttentionStageParams product_attention_stage_defaults() {
  at::AttentionStageParams p;
  p.fit_budget = 1;
  p.fit_interval = 2;
  return p;
}

AttentionConfig attention_config_from_json(const json& section) {
  AttentionConfig c;
  SectionReader r(section, "attention");
  r.boolean("enabled", c.enabled);
  r.boolean("keep_landmarks", c.stage.keep_landmarks);
  r.integer("fit_budget", c.stage.fit_budget);
  r.integer("fit_interval", c.stage.fit_interval);
  r.section("landmarks", [&](SectionReader& s) { read_landmarks(s, c.landmarks); });
  r.section("camera", [&](SectionReader& s) { read_camera(s, c.stage.intrinsics); });
  r.section("pose", [&](SectionReader& s) {
    s.number("front_half_width_deg", c.stage.pose_bounds.front_half_width_deg);
    s.number("smoothing", c.stage.smoothing);
  });
  r.section("vfoa", [&](SectionReader& s) {
    s.number("max_angle_deg", c.stage.vfoa.max_angle_deg);
    s.number("default_range_m", c.stage.vfoa.default_range_m);
    s.boolean("robot_target", c.stage.vfoa.robot_target);
    s.number("robot_angle_deg", c.stage.vfoa.robot_angle_deg);
  });
  r.section("objects", [&](SectionReader& s) { read_objects(s, c); });
  r.finish();
  return c;
}

}  // namespace minder::server
