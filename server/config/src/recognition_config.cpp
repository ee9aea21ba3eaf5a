#include <minder/server/config/recognition_config.hpp>

#include <minder/server/config/section_reader.hpp>

#include <string>

namespace minder::server {
namespace rec = core::recognize;
using nlohmann::json;

rec::RecognizerParams product_recognizer_defaults() {
  rec::RecognizerParams p;
  p.normalize.align_eyes = true;
  return p;
}

rec::RecognitionStageParams product_recognition_stage_defaults() {
  rec::RecognitionStageParams p;
  p.align_budget = 1;
  return p;
}

RecognitionConfig parse_recognition_config(const json& recognition) {
  RecognitionConfig c;
  rec::RecognizerParams& p = c.recognizer;
  SectionReader r(recognition, "recognition");
  r.choice("method", p.method, rec::parse_method);
  r.section("normalize", [&](SectionReader& n) {
    n.integer("width", p.normalize.size.width);
    n.integer("height", p.normalize.size.height);
    n.choice("lighting", p.normalize.lighting, rec::parse_lighting);
    n.number("clahe_clip", p.normalize.clahe_clip);
    n.integer("clahe_tiles", p.normalize.clahe_tiles);
    n.boolean("align_eyes", p.normalize.align_eyes);
    n.number("eye_row", p.normalize.eye_row);
    n.number("eye_distance", p.normalize.eye_distance);
  });
  r.section("dcv", [&](SectionReader& d) {
    d.choice("features", p.dcv.features, rec::parse_feature_kind);
    d.integer("lbp_cell", p.dcv.lbp.cell);
    d.integer("lbp_stride", p.dcv.lbp.stride);
    d.boolean("standardize", p.dcv.standardize);
    d.number("null_tolerance", p.dcv.null_tolerance);
    d.number("null_energy", p.dcv.null_energy);
  });
  r.section("eigen", [&](SectionReader& e) { e.integer("components", p.eigen.components); });
  r.section("fisher", [&](SectionReader& f) { f.integer("components", p.fisher.components); });
  r.section("lbph", [&](SectionReader& l) {
    l.integer("radius", p.lbph.radius);
    l.integer("neighbors", p.lbph.neighbors);
    l.integer("grid_x", p.lbph.grid_x);
    l.integer("grid_y", p.lbph.grid_y);
  });
  r.section("threshold", [&](SectionReader& t) {
    t.integer("max_folds", p.threshold.max_folds);
    t.number("stranger_cost", p.threshold.stranger_cost);
    t.number("class_weight", p.threshold.class_weight);
    t.number("margin", p.threshold.margin);
    t.number("max_stranger_accept", p.threshold.max_stranger_accept);
  });
  r.section("cohort", [&](SectionReader& k) {
    k.nullable_string("path", c.cohort_path);
    k.integer("first", c.cohort_first);
  });
  r.section("vote", [&](SectionReader& v) {
    v.integer("window", c.stage.vote.window);
    v.integer("min_votes", c.stage.vote.min_votes);
    if (c.stage.vote.min_votes > c.stage.vote.window)
      v.fail("min_votes", "must not exceed recognition.vote.window");
    v.number("unname_ratio", c.stage.vote.unname_ratio);
  });
  r.section("strangers", [&](SectionReader& s) {
    s.boolean("enabled", c.strangers.enabled);
    s.number("retention_days", c.strangers.retention_days);
    s.integer("max_strangers", c.strangers.max_strangers);
    s.integer("thumbnails_per_stranger", c.strangers.thumbnails_per_stranger);
    s.integer("crops_per_sighting", c.strangers.crops_per_sighting);
    s.number("max_distance", c.strangers.grouping.max_distance);
  });
  c.strangers.vote_window = c.stage.vote.window;
  r.number("min_face_px", c.stage.min_face_px);
  r.integer("align_interval", c.stage.align_interval);
  r.integer("align_budget", c.stage.align_budget);
  r.finish();
  const cv::Size crop = p.normalize.size;
  if (p.method == rec::Method::dcv && p.dcv.features == rec::FeatureKind::lbp &&
      rec::lbp_feature_size(crop, p.dcv.lbp) == 0)
    throw ConfigError("recognition.dcv.lbp_cell", "larger than the normalised crop");
  return c;
}

}  // namespace minder::server
