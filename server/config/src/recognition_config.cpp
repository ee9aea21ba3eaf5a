#include <minder/server/config/recognition_config.hpp>

#include <minder/server/config/section_reader.hpp>

#include <string>

namespace minder::server {
namespace {

namespace rec = core::recognize;
using nlohmann::json;

constexpr auto kAbove = SectionReader::Lower::exclusive;

}  // namespace

RecognitionConfig parse_recognition_config(const json& recognition, RecognitionConfig base) {
  RecognitionConfig c = std::move(base);
  rec::RecognizerParams& p = c.recognizer;
  SectionReader r(recognition, "recognition");
  r.choice("method", p.method, rec::parse_method, "dcv, eigen, fisher, lbph");
  r.section("normalize", [&](SectionReader& n) {
    n.integer("width", p.normalize.size.width, 8, 256);
    n.integer("height", p.normalize.size.height, 8, 256);
    n.choice("lighting", p.normalize.lighting, rec::parse_lighting, "none, equalize, clahe, tan_triggs");
    n.number("clahe_clip", p.normalize.clahe_clip, 0, 100, kAbove);
    n.integer("clahe_tiles", p.normalize.clahe_tiles, 1, 16);
    n.boolean("align_eyes", p.normalize.align_eyes);
    n.number("eye_row", p.normalize.eye_row, 0, 1, kAbove);
    n.number("eye_distance", p.normalize.eye_distance, 0, 1, kAbove);
  });
  r.section("dcv", [&](SectionReader& d) {
    d.choice("features", p.dcv.features, rec::parse_feature_kind, "pixels, lbp");
    d.integer("lbp_cell", p.dcv.lbp.cell, 4, 64);
    d.integer("lbp_stride", p.dcv.lbp.stride, 1, 64);
    d.boolean("standardize", p.dcv.standardize);
    d.number("null_tolerance", p.dcv.null_tolerance, 0, 0.1, kAbove);
    d.number("null_energy", p.dcv.null_energy, 0, 1, kAbove);
  });
  r.section("eigen", [&](SectionReader& e) { e.integer("components", p.eigen.components, 0, 10000); });
  r.section("fisher", [&](SectionReader& f) { f.integer("components", p.fisher.components, 0, 10000); });
  r.section("lbph", [&](SectionReader& l) {
    l.integer("radius", p.lbph.radius, 1, 8);
    l.integer("neighbors", p.lbph.neighbors, 4, 16);
    l.integer("grid_x", p.lbph.grid_x, 1, 32);
    l.integer("grid_y", p.lbph.grid_y, 1, 32);
  });
  r.section("threshold", [&](SectionReader& t) {
    t.integer("max_folds", p.threshold.max_folds, 2, 20);
    t.number("stranger_cost", p.threshold.stranger_cost, 0, 1000, kAbove);
    t.number("class_weight", p.threshold.class_weight, 0, 1);
    t.number("margin", p.threshold.margin, 0, 2, kAbove);
    t.number("max_stranger_accept", p.threshold.max_stranger_accept, 0, 1);
  });
  r.section("cohort", [&](SectionReader& k) {
    k.nullable_string("path", c.cohort_path);
    k.integer("first", c.cohort_first, 1, 100000);
  });
  r.section("vote", [&](SectionReader& v) {
    v.integer("window", c.stage.vote.window, 1, 100);
    v.integer("min_votes", c.stage.vote.min_votes, 1, 100);
    if (c.stage.vote.min_votes > c.stage.vote.window)
      v.fail("min_votes", "must not exceed recognition.vote.window");
  });
  r.section("strangers", [&](SectionReader& s) {
    s.boolean("enabled", c.strangers.enabled);
    s.number("retention_days", c.strangers.retention_days, 0, 3650, kAbove);
    s.integer("max_strangers", c.strangers.max_strangers, 1, 10000);
    s.integer("thumbnails_per_stranger", c.strangers.thumbnails_per_stranger, 1, 50);
    s.integer("crops_per_sighting", c.strangers.crops_per_sighting, 1, 20);
    s.number("max_distance", c.strangers.grouping.max_distance, 0, 2, kAbove);
  });
  c.strangers.vote_window = c.stage.vote.window;
  r.number("min_face_px", c.stage.min_face_px, 1, 1000);
  r.integer("align_interval", c.stage.align_interval, 1, 1000);
  r.integer("align_budget", c.stage.align_budget, 0, 1000);
  r.finish();
  const cv::Size crop = p.normalize.size;
  if (p.method == rec::Method::dcv && p.dcv.features == rec::FeatureKind::lbp &&
      rec::lbp_feature_size(crop, p.dcv.lbp) == 0)
    throw ConfigError("recognition.dcv.lbp_cell", "larger than the normalised crop");
  return c;
}

}  // namespace minder::server
