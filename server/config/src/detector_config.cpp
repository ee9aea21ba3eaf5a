#include <minder/server/config/detector_config.hpp>
#include <minder/server/config/section_reader.hpp>

#include <string>

namespace minder::server {

namespace {

constexpr double kInf = SectionReader::kNoLimit;

void read_haar(SectionReader& s, core::HaarParams& p) {
  s.string("cascade", p.cascade);
  s.choice("grouping", p.grouping, core::haar_grouping_from_string, "opencv, paper");
  s.number("scale_factor", p.scale_factor, 1.01, 2.0);
  s.integer("min_neighbors", p.min_neighbors, 0, 100);
  s.number("cluster_distance", p.cluster_distance, 0.01, 2.0);
  s.integer("min_size", p.min_size, 1, 4096);
  s.number("min_size_fraction", p.min_size_fraction, 0.0, 1.0);
  s.number("max_size_fraction", p.max_size_fraction, 0.01, 1.0);
}

void read_skin(SectionReader& s, core::SkinParams& p) {
  s.choice("rule", p.rule, core::skin_rule_from_string, "ycrcb, uv_simple, uv_linear, uv_nonlinear");
  s.integer("pyramid_levels", p.pyramid_levels, 0, 4);
  s.integer("median_kernel", p.median_kernel, 1, 31);
  if (p.median_kernel % 2 == 0) s.fail("median_kernel", "must be odd");
  s.integer("morph_iterations", p.morph_iterations, 0, 10);
  s.number("min_area_fraction", p.min_area_fraction, 0.0, 1.0);
  s.number("min_ratio", p.min_ratio, 1.0, 10.0);
  s.number("max_ratio", p.max_ratio, 1.0, 10.0);
  if (p.max_ratio < p.min_ratio) s.fail("max_ratio", "must be >= min_ratio");
  s.number("colour_weight", p.colour_weight, 0.0, 1.0);
  s.number("geometry_weight", p.geometry_weight, 0.0, 1.0);
  s.number("min_score", p.min_score, 0.0, 1.0);
}

void read_dnn(SectionReader& s, core::DnnParams& p) {
  s.nullable_string("config", p.config);
  s.number("min_confidence", p.min_confidence, 0.0, 1.0);
  s.integer("input_size", p.input_size, 32, 1024);
}

void read_hog(SectionReader& s, core::HogParams& p) {
  s.integer("upsample", p.upsample, 0, 3);
  s.number("min_score", p.min_score, -kInf, kInf);
}

void read_fused(SectionReader& s, core::FusedParams& p) {
  s.string("cascade", p.cascade);
  s.number("proposal_scale", p.proposal_scale, 0.01, 1.0);
  s.number("scale_factor", p.scale_factor, 1.01, 2.0);
  s.boolean("octave_scan", p.octave_scan);
  s.integer("coarse_stages", p.coarse_stages, 0, 1000);
  s.integer("small_coarse_stages", p.small_coarse_stages, 0, 1000);
  s.integer("min_neighbors", p.min_neighbors, 0, 100);
  s.integer("min_size", p.min_size, 1, 4096);
  s.number("min_size_fraction", p.min_size_fraction, 0.0, 1.0);
  s.number("max_size_fraction", p.max_size_fraction, 0.01, 1.0);
  s.number("min_skin_share", p.min_skin_share, 0.0, 1.0);
  s.number("skinless_min_score", p.skinless_min_score, -kInf, kInf);
  s.number("max_search_share", p.max_search_share, 0.0, 1.0);
  s.number("verify_margin", p.verify_margin, 0.0, 2.0);
  s.integer("verify_size", p.verify_size, 80, 400);
  s.integer("verify_levels", p.verify_levels, 0, 10);
  s.number("verify_min_score", p.verify_min_score, -kInf, kInf);
  s.integer("direct_scan_pixels", p.direct_scan_pixels, 0, 100000000);
  s.boolean("candidate_between_levels", p.candidate_between_levels);
}

}  // namespace

core::DetectorParams detector_params_from_json(const nlohmann::json& section) {
  core::DetectorParams params;
  SectionReader top(section, "detector");
  top.choice("method", params.method, core::detector_method_from_string, "haar, skin, dnn, hog, fused");
  top.nullable_string("dnn_model", params.dnn.model);
  top.section("haar", [&](SectionReader& s) { read_haar(s, params.haar); });
  top.section("skin", [&](SectionReader& s) { read_skin(s, params.skin); });
  top.section("dnn", [&](SectionReader& s) { read_dnn(s, params.dnn); });
  top.section("hog", [&](SectionReader& s) { read_hog(s, params.hog); });
  top.section("fused", [&](SectionReader& s) { read_fused(s, params.fused); });
  top.finish();
  if (params.method == core::DetectorMethod::dnn && params.dnn.model.empty())
    throw ConfigError("detector.dnn_model", "must be set when detector.method is \"dnn\"");
  return params;
}

}  // namespace minder::server
