#include <minder/server/config/attention_config.hpp>
#include <minder/server/config_error.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace minder::server {
namespace {

using nlohmann::json;
namespace at = core::attention;
constexpr double kInf = std::numeric_limits<double>::infinity();

// Reads the keys of one object at a dotted path; a key it was never asked about is refused
// by finish(), so a typo cannot pass silently.
class Reader {
 public:
  Reader(const json& value, std::string path) : value_(value), path_(std::move(path)) {
    if (!value_.is_object()) throw ConfigError(path_, "must be an object");
  }

  [[nodiscard]] const std::string& path() const { return path_; }
  [[nodiscard]] std::string at(const std::string& key) const { return path_ + "." + key; }

  [[nodiscard]] const json* find(const char* key) {
    seen_.emplace_back(key);
    const auto it = value_.find(key);
    return it == value_.end() ? nullptr : &*it;
  }

  void boolean(const char* key, bool& out) {
    if (const json* v = find(key)) {
      if (!v->is_boolean()) throw ConfigError(at(key), "must be true or false");
      out = v->get<bool>();
    }
  }

  // lo_open: the lower bound itself is refused (exclusiveMinimum).
  void number(const char* key, double& out, double lo, double hi, bool lo_open = false) {
    if (const json* v = find(key)) out = checked(key, *v, lo, hi, lo_open);
  }

  void optional_number(const char* key, std::optional<double>& out, double lo, double hi, bool lo_open) {
    if (const json* v = find(key)) {
      if (v->is_null()) out.reset();
      else out = checked(key, *v, lo, hi, lo_open);
    }
  }

  void integer(const char* key, int& out, int lo, int hi) {
    if (const json* v = find(key)) {
      if (!v->is_number_integer()) throw ConfigError(at(key), "must be an integer");
      const auto i = v->get<long long>();
      if (i < lo || i > hi) throw ConfigError(at(key), "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
      out = static_cast<int>(i);
    }
  }

  void string(const char* key, std::string& out, bool nullable) {
    if (const json* v = find(key)) {
      if (nullable && v->is_null()) {
        out.clear();
      } else if (!v->is_string() || v->get<std::string>().empty()) {
        throw ConfigError(at(key), nullable ? "must be a non-empty string or null" : "must be a non-empty string");
      } else {
        out = v->get<std::string>();
      }
    }
  }

  [[nodiscard]] std::optional<Reader> child(const char* key) {
    const json* v = find(key);
    if (!v) return std::nullopt;
    return Reader(*v, at(key));
  }

  void finish() const {
    for (const auto& [key, v] : value_.items())
      if (std::find(seen_.begin(), seen_.end(), key) == seen_.end()) throw ConfigError(at(key), "unknown key");
  }

 private:
  double checked(const char* key, const json& v, double lo, double hi, bool lo_open) const {
    if (!v.is_number()) throw ConfigError(at(key), "must be a number");
    const double d = v.get<double>();
    if (!std::isfinite(d) || (lo_open ? d <= lo : d < lo) || d > hi)
      throw ConfigError(at(key), std::string("must be ") + (lo_open ? "> " : ">= ") + std::to_string(lo) +
                                     (std::isinf(hi) ? "" : " and <= " + std::to_string(hi)));
    return d;
  }

  const json& value_;
  std::string path_;
  std::vector<std::string> seen_;
};

void read_landmarks(Reader r, at::LandmarkParams& p) {
  if (const json* v = r.find("method")) {
    const std::string m = v->is_string() ? v->get<std::string>() : "";
    if (m == "dlib") p.method = at::LandmarkMethod::dlib;
    else if (m == "lbf") p.method = at::LandmarkMethod::lbf;
    else throw ConfigError(r.at("method"), "must be one of dlib, lbf");
  }
  r.string("dlib_model", p.dlib_model, false);
  r.integer("dlib_cascades", p.dlib_cascades, 0, 100);
  r.string("lbf_model", p.lbf_model, true);
  r.number("box_scale", p.box_scale, 0.5, 2.0);
  r.number("box_shift", p.box_shift, -0.5, 0.5);
  r.finish();
  if (p.method == at::LandmarkMethod::lbf && p.lbf_model.empty())
    throw ConfigError(r.at("lbf_model"), "is required when method is lbf");
}

void read_camera(Reader r, std::optional<at::CameraIntrinsics>& out) {
  std::array<std::optional<double>, 4> v;
  r.optional_number("fx", v[0], 0.0, kInf, true);
  r.optional_number("fy", v[1], 0.0, kInf, true);
  r.optional_number("cx", v[2], 0.0, kInf, false);
  r.optional_number("cy", v[3], 0.0, kInf, false);
  r.finish();
  const auto given = std::count_if(v.begin(), v.end(), [](const auto& x) { return x.has_value(); });
  if (given == 0) {
    out.reset();
    return;
  }
  if (given != 4) throw ConfigError(r.path(), "give all of fx, fy, cx, cy or none");
  out = at::CameraIntrinsics{*v[0], *v[1], *v[2], *v[3]};
}

void read_objects(Reader r, AttentionConfig& c) {
  at::AttentionStageParams& s = c.stage;
  r.boolean("detect", s.detect_objects);
  r.integer("detect_every", s.detect_every, 1, 10000);
  r.number("scene_hfov_deg", c.scene_hfov_deg, 10.0, 170.0);
  if (const json* v = r.find("sobel_ksize")) {
    if (!v->is_number_integer() || (*v != 1 && *v != 3 && *v != 5 && *v != 7))
      throw ConfigError(r.at("sobel_ksize"), "must be one of 1, 3, 5, 7");
    s.objects.sobel_ksize = v->get<int>();
  }
  r.integer("morph_size", s.objects.morph_size, 1, 51);
  r.integer("dilate_iterations", s.objects.dilate_iterations, 0, 20);
  r.integer("erode_iterations", s.objects.erode_iterations, 0, 20);
  r.number("edge_threshold", s.objects.edge_threshold, 0.0, 255.0);
  r.number("min_area", s.objects.min_area, 0.0, kInf);
  r.number("max_area_fraction", s.objects.max_area_fraction, 0.0, 1.0, true);
  r.finish();
}

}  // namespace

AttentionConfig attention_config_from_json(const json& section) {
  AttentionConfig c;
  Reader r(section, "attention");
  r.boolean("enabled", c.enabled);
  r.boolean("keep_landmarks", c.stage.keep_landmarks);
  r.integer("fit_budget", c.stage.fit_budget, 0, 1000);
  r.integer("fit_interval", c.stage.fit_interval, 1, 1000);
  if (auto s = r.child("landmarks")) read_landmarks(*s, c.landmarks);
  if (auto s = r.child("camera")) read_camera(*s, c.stage.intrinsics);
  if (auto s = r.child("pose")) {
    s->number("front_half_width_deg", c.stage.pose_bounds.front_half_width_deg, 1.0, 60.0);
    s->number("smoothing", c.stage.smoothing, 0.0, 1.0, true);
    s->finish();
  }
  if (auto s = r.child("vfoa")) {
    s->number("max_angle_deg", c.stage.vfoa.max_angle_deg, 0.0, 90.0);
    s->number("default_range_m", c.stage.vfoa.default_range_m, 0.0, 100.0, true);
    s->boolean("robot_target", c.stage.vfoa.robot_target);
    s->number("robot_angle_deg", c.stage.vfoa.robot_angle_deg, 0.0, 90.0);
    s->finish();
  }
  if (auto s = r.child("objects")) read_objects(*s, c);
  r.finish();
  return c;
}

}  // namespace minder::server
