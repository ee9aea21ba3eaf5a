#include <minder/server/config/detector_config.hpp>
#include <minder/server/config/section_reader.hpp>

#include <string>

namespace minder::server {

namespace {

void read_haar(SectionReader& s, core::HaarParams& p) {
  s.string("cascade", p.cascade);
  s.choice("grouping", p.grouping, core::haar_grouping_from_string);
  s.number("scale_factor", p.scale_factor);
  s.integer("min_neighbors", p.min_neighbors);
  s.number("cluster_distance", p.cluster_distance);
  s.integer("min_size", p.min_size);
  s.number("min_size_fraction", p.min_size_fraction);
  s.number("max_size_fraction", p.max_size_fraction);
}

void read_skin(SectionReader& s, core::SkinParams& p) {
  s.choice("rule", p.rule, core::skin_rule_from_string);
  s.integer("pyramid_levels", p.pyramid_levels);
  s.integer("median_kernel", p.median_kernel);
  if (p.median_kernel % 2 == 0) s.fail("median_kernel", "must be odd");
  s.integer("morph_iterations", p.morph_iterations);
  s.number("min_area_fraction", p.min_area_fraction);
  s.number("min_ratio", p.min_ratio);
  s.number("max_ratio", p.max_ratio);
  if (p.max_ratio < p.min_ratio) s.fail("max_ratio", "must be >= min_ratio");
  s.number("colour_weight", p.colour_weight);
  s.number("geometry_weight", p.geometry_weight);
  s.number("min_score", p.min_score);
}

void read_dnn(SectionReader& s, core::DnnParams& p) {
  s.nullable_string("config", p.config);
  s.number("min_confidence", p.min_confidence);
  s.integer("input_size", p.input_size);
}

void read_hog(SectionReader& s, core::HogParams& p) {
  s.integer("upsample", p.upsample);
  s.number("min_score", p.min_score);
}

void read_fused(SectionReader& s, core::FusedParams& p) {
  s.string("cascade", p.cascade);
  s.number("proposal_scale", p.proposal_scale);
  s.number("scale_factor", p.scale_factor);
  s.boolean("octave_scan", p.octave_scan);
  s.integer("coarse_stages", p.coarse_stages);
  s.integer("small_coarse_stages", p.small_coarse_stages);
  s.integer("min_neighbors", p.min_neighbors);
  s.integer("min_size", p.min_size);
  s.number("min_size_fraction", p.min_size_fraction);
  s.number("max_size_fraction", p.max_size_fraction);
  s.number("min_skin_share", p.min_skin_share);
  s.number("skinless_min_score", p.skinless_min_score);
  s.number("max_search_share", p.max_search_share);
  s.number("verify_margin", p.verify_margin);
  s.integer("verify_size", p.verify_size);
  s.integer("verify_levels", p.verify_levels);
  s.number("verify_min_score", p.verify_min_score);
  s.integer("direct_scan_pixels", p.direct_scan_pixels);
  s.boolean("candidate_between_levels", p.candidate_between_levels);
}

}  // namespace

core::DetectorParams detector_params_from_json(const nlohmann::json& section) {
  core::DetectorParams params;
  SectionReader top(section, "detector");
  top.choice("method", params.method, core::detector_method_from_string);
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
