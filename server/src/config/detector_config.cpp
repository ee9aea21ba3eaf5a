#include <minder/server/config/detector_config.hpp>
#include <minder/server/config_error.hpp>

#include <initializer_list>
#include <limits>
#include <string>

namespace minder::server {

namespace {

using nlohmann::json;
constexpr double kInf = std::numeric_limits<double>::infinity();

// One config object at a dotted path: typed reads with range checks, unknown keys refused.
class Section {
 public:
  Section(const json& value, std::string path, std::initializer_list<const char*> keys)
      : value_(value), path_(std::move(path)) {
    if (!value.is_object()) throw ConfigError(path_, "must be an object");
    for (const auto& [key, v] : value.items()) {
      bool known = false;
      for (const char* k : keys) known = known || key == k;
      if (!known) throw ConfigError(at(key), "unknown key");
    }
  }

  [[nodiscard]] std::string at(const std::string& key) const { return path_ + "." + key; }
  [[nodiscard]] bool has(const char* key) const { return value_.contains(key); }
  [[nodiscard]] const json& raw(const char* key) const { return value_.at(key); }

  void string(const char* key, std::string& out, bool allow_null = false) const {
    if (!has(key)) return;
    const json& v = raw(key);
    if (allow_null && v.is_null()) {
      out.clear();
      return;
    }
    if (!v.is_string()) throw ConfigError(at(key), allow_null ? "must be a string or null" : "must be a string");
    out = v.get<std::string>();
    if (out.empty() && !allow_null) throw ConfigError(at(key), "must not be empty");
  }

  void number(const char* key, double& out, double lo, double hi) const {
    if (!has(key)) return;
    const json& v = raw(key);
    if (!v.is_number()) throw ConfigError(at(key), "must be a number");
    const double d = v.get<double>();
    if (d < lo || d > hi)
      throw ConfigError(at(key), "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    out = d;
  }

  void integer(const char* key, int& out, int lo, int hi) const {
    if (!has(key)) return;
    const json& v = raw(key);
    if (!v.is_number_integer()) throw ConfigError(at(key), "must be an integer");
    const auto i = v.get<long long>();
    if (i < lo || i > hi)
      throw ConfigError(at(key), "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    out = static_cast<int>(i);
  }

  template <class E, class Parse>
  void name(const char* key, E& out, Parse parse, const char* choices) const {
    if (!has(key)) return;
    const json& v = raw(key);
    const auto parsed = v.is_string() ? parse(v.get<std::string>()) : std::nullopt;
    if (!parsed) throw ConfigError(at(key), std::string("must be one of ") + choices);
    out = *parsed;
  }

 private:
  const json& value_;
  std::string path_;
};

void read_haar(const Section& s, core::HaarParams& p) {
  s.string("cascade", p.cascade);
  s.name("grouping", p.grouping, core::haar_grouping_from_string, "opencv, paper");
  s.number("scale_factor", p.scale_factor, 1.01, 2.0);
  s.integer("min_neighbors", p.min_neighbors, 0, 100);
  s.number("cluster_distance", p.cluster_distance, 0.01, 2.0);
  s.integer("min_size", p.min_size, 1, 4096);
  s.number("min_size_fraction", p.min_size_fraction, 0.0, 1.0);
  s.number("max_size_fraction", p.max_size_fraction, 0.01, 1.0);
}

void read_skin(const Section& s, core::SkinParams& p) {
  s.name("rule", p.rule, core::skin_rule_from_string, "ycrcb, uv_simple, uv_linear, uv_nonlinear");
  s.integer("pyramid_levels", p.pyramid_levels, 0, 4);
  s.integer("median_kernel", p.median_kernel, 1, 31);
  if (p.median_kernel % 2 == 0) throw ConfigError(s.at("median_kernel"), "must be odd");
  s.integer("morph_iterations", p.morph_iterations, 0, 10);
  s.number("min_area_fraction", p.min_area_fraction, 0.0, 1.0);
  s.number("min_ratio", p.min_ratio, 1.0, 10.0);
  s.number("max_ratio", p.max_ratio, 1.0, 10.0);
  if (p.max_ratio < p.min_ratio) throw ConfigError(s.at("max_ratio"), "must be >= min_ratio");
  s.number("colour_weight", p.colour_weight, 0.0, 1.0);
  s.number("geometry_weight", p.geometry_weight, 0.0, 1.0);
  s.number("min_score", p.min_score, 0.0, 1.0);
}

void read_dnn(const Section& s, core::DnnParams& p) {
  s.string("config", p.config, true);
  s.number("min_confidence", p.min_confidence, 0.0, 1.0);
  s.integer("input_size", p.input_size, 32, 1024);
}

void read_hog(const Section& s, core::HogParams& p) {
  s.integer("upsample", p.upsample, 0, 3);
  s.number("min_score", p.min_score, -kInf, kInf);
}

void read_fused(const Section& s, core::FusedParams& p) {
  s.string("cascade", p.cascade);
  s.number("proposal_scale", p.proposal_scale, 0.01, 1.0);
  s.number("scale_factor", p.scale_factor, 1.01, 2.0);
  s.integer("min_neighbors", p.min_neighbors, 0, 100);
  s.integer("min_size", p.min_size, 1, 4096);
  s.number("min_size_fraction", p.min_size_fraction, 0.0, 1.0);
  s.number("max_size_fraction", p.max_size_fraction, 0.01, 1.0);
  s.number("min_skin_share", p.min_skin_share, 0.0, 1.0);
  s.number("max_search_share", p.max_search_share, 0.0, 1.0);
  s.number("verify_margin", p.verify_margin, 0.0, 2.0);
  s.integer("verify_size", p.verify_size, 80, 400);
  s.integer("verify_levels", p.verify_levels, 0, 10);
  s.number("verify_min_score", p.verify_min_score, -kInf, kInf);
}

}  // namespace

core::DetectorParams detector_params_from_json(const nlohmann::json& section) {
  core::DetectorParams params;
  const Section top(section, "detector", {"method", "dnn_model", "haar", "skin", "dnn", "hog", "fused"});
  top.name("method", params.method, core::detector_method_from_string, "haar, skin, dnn, hog, fused");
  top.string("dnn_model", params.dnn.model, true);
  if (top.has("haar"))
    read_haar(Section(top.raw("haar"), top.at("haar"),
                      {"cascade", "grouping", "scale_factor", "min_neighbors", "cluster_distance",
                       "min_size", "min_size_fraction", "max_size_fraction"}),
              params.haar);
  if (top.has("skin"))
    read_skin(Section(top.raw("skin"), top.at("skin"),
                      {"rule", "pyramid_levels", "median_kernel", "morph_iterations", "min_area_fraction",
                       "min_ratio", "max_ratio", "colour_weight", "geometry_weight", "min_score"}),
              params.skin);
  if (top.has("dnn"))
    read_dnn(Section(top.raw("dnn"), top.at("dnn"), {"config", "min_confidence", "input_size"}), params.dnn);
  if (top.has("hog")) read_hog(Section(top.raw("hog"), top.at("hog"), {"upsample", "min_score"}), params.hog);
  if (top.has("fused"))
    read_fused(Section(top.raw("fused"), top.at("fused"),
                       {"cascade", "proposal_scale", "scale_factor", "min_neighbors", "min_size",
                        "min_size_fraction", "max_size_fraction", "min_skin_share", "max_search_share",
                        "verify_margin", "verify_size", "verify_levels", "verify_min_score"}),
               params.fused);
  if (params.method == core::DetectorMethod::dnn && params.dnn.model.empty())
    throw ConfigError("detector.dnn_model", "must be set when detector.method is \"dnn\"");
  return params;
}

}  // namespace minder::server
