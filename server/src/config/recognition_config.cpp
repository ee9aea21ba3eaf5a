#include <minder/server/config/recognition_config.hpp>

#include <minder/server/config_error.hpp>

#include <set>
#include <string>

namespace minder::server {
namespace {

namespace rec = core::recognize;
using nlohmann::json;

// Reads one JSON object, key by key, each read checking type and range; done() rejects keys
// that were never read.
class Reader {
 public:
  Reader(const json& v, std::string path) : v_(v), path_(std::move(path)) {
    if (!v_.is_object()) throw ConfigError(path_, "must be an object");
  }
  ~Reader() = default;
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;

  template <class T>
  void integer(const char* key, T& out, long long lo, long long hi) {
    if (const json* x = take(key)) {
      if (!x->is_number_integer()) throw ConfigError(key_of(key), "must be an integer");
      const auto n = x->get<long long>();
      if (n < lo || n > hi)
        throw ConfigError(key_of(key), "must be between " + std::to_string(lo) + " and " + std::to_string(hi));
      out = static_cast<T>(n);
    }
  }
  // lo is exclusive when `open`.
  template <class T>
  void number(const char* key, T& out, double lo, double hi, bool open = false) {
    if (const json* x = take(key)) {
      if (!x->is_number()) throw ConfigError(key_of(key), "must be a number");
      const double d = x->get<double>();
      if (d < lo || d > hi || (open && d <= lo))
        throw ConfigError(key_of(key), std::string("must be ") + (open ? "> " : ">= ") + std::to_string(lo) +
                                           " and <= " + std::to_string(hi));
      out = static_cast<T>(d);
    }
  }
  void boolean(const char* key, bool& out) {
    if (const json* x = take(key)) {
      if (!x->is_boolean()) throw ConfigError(key_of(key), "must be true or false");
      out = x->get<bool>();
    }
  }
  template <class T, class Parse>
  void choice(const char* key, T& out, Parse parse, const char* allowed) {
    if (const json* x = take(key)) {
      const auto v = x->is_string() ? parse(x->get<std::string>()) : std::nullopt;
      if (!v) throw ConfigError(key_of(key), std::string("must be one of ") + allowed);
      out = *v;
    }
  }
  // The nested section at `key`, read by `f(Reader&)`, if present.
  template <class F>
  void section(const char* key, F f) {
    if (const json* x = take(key)) {
      Reader r(*x, key_of(key));
      f(r);
      r.done();
    }
  }
  void done() const {
    for (const auto& [k, v] : v_.items())
      if (!seen_.count(k)) throw ConfigError(path_ + "." + k, "unknown key");
  }

 private:
  const json* take(const char* key) {
    seen_.insert(key);
    const auto it = v_.find(key);
    return it == v_.end() ? nullptr : &*it;
  }
  std::string key_of(const char* key) const { return path_ + "." + key; }

  const json& v_;
  std::string path_;
  std::set<std::string> seen_;
};

}  // namespace

RecognitionConfig parse_recognition_config(const json& recognition, RecognitionConfig base) {
  RecognitionConfig c = std::move(base);
  rec::RecognizerParams& p = c.recognizer;
  Reader r(recognition, "recognition");
  r.choice("method", p.method, rec::parse_method, "dcv, eigen, fisher, lbph");
  r.section("normalize", [&](Reader& n) {
    n.integer("width", p.normalize.size.width, 8, 256);
    n.integer("height", p.normalize.size.height, 8, 256);
    n.choice("lighting", p.normalize.lighting, rec::parse_lighting, "none, equalize, clahe, tan_triggs");
    n.number("clahe_clip", p.normalize.clahe_clip, 0, 100, true);
    n.integer("clahe_tiles", p.normalize.clahe_tiles, 1, 16);
    n.number("eye_row", p.normalize.eye_row, 0, 1, true);
    n.number("eye_distance", p.normalize.eye_distance, 0, 1, true);
  });
  r.section("dcv", [&](Reader& d) {
    d.choice("features", p.dcv.features, rec::parse_feature_kind, "pixels, lbp");
    d.integer("lbp_cell", p.dcv.lbp.cell, 4, 64);
    d.integer("lbp_stride", p.dcv.lbp.stride, 1, 64);
    d.boolean("standardize", p.dcv.standardize);
    d.number("null_tolerance", p.dcv.null_tolerance, 0, 0.1, true);
    d.number("null_energy", p.dcv.null_energy, 0, 1, true);
  });
  r.section("eigen", [&](Reader& e) { e.integer("components", p.eigen.components, 0, 10000); });
  r.section("fisher", [&](Reader& f) { f.integer("components", p.fisher.components, 0, 10000); });
  r.section("lbph", [&](Reader& l) {
    l.integer("radius", p.lbph.radius, 1, 8);
    l.integer("neighbors", p.lbph.neighbors, 4, 16);
    l.integer("grid_x", p.lbph.grid_x, 1, 32);
    l.integer("grid_y", p.lbph.grid_y, 1, 32);
  });
  r.section("threshold", [&](Reader& t) {
    t.integer("max_folds", p.threshold.max_folds, 2, 20);
    t.number("stranger_cost", p.threshold.stranger_cost, 0, 1000, true);
    t.number("class_weight", p.threshold.class_weight, 0, 1);
    t.number("margin", p.threshold.margin, 0, 2, true);
  });
  r.section("vote", [&](Reader& v) {
    v.integer("window", c.stage.vote.window, 1, 100);
    v.integer("min_votes", c.stage.vote.min_votes, 1, 100);
    if (c.stage.vote.min_votes > c.stage.vote.window)
      throw ConfigError("recognition.vote.min_votes", "must not exceed recognition.vote.window");
  });
  r.number("min_face_px", c.stage.min_face_px, 1, 1000);
  r.done();
  const cv::Size crop = p.normalize.size;
  if (p.method == rec::Method::dcv && p.dcv.features == rec::FeatureKind::lbp &&
      rec::lbp_feature_size(crop, p.dcv.lbp) == 0)
    throw ConfigError("recognition.dcv.lbp_cell", "larger than the normalised crop");
  return c;
}

}  // namespace minder::server
