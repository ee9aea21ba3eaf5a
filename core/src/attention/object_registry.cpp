#include <minder/core/attention/object_registry.hpp>

#include <minder/core/detect/grouping.hpp>

#include <algorithm>
#include <cmath>

namespace minder::core::attention {
namespace {

constexpr double kDegPerRad = 180.0 / CV_PI;

std::optional<ValidationError> validate_box(const cv::Rect2f& b) {
  if (!std::isfinite(b.x) || !std::isfinite(b.y) || !std::isfinite(b.width) || !std::isfinite(b.height))
    return ValidationError{"box", "box coordinates must be finite numbers"};
  if (b.width <= 0.f || b.height <= 0.f) return ValidationError{"box", "box width and height must be > 0"};
  if (b.x < 0.f || b.y < 0.f) return ValidationError{"box", "box x and y must be >= 0 (scene image pixels)"};
  return std::nullopt;
}

std::optional<ValidationError> validate_bearing(double bearing) {
  if (!std::isfinite(bearing) || bearing < -180.0 || bearing > 180.0)
    return ValidationError{"bearing_deg", "bearing_deg must be within [-180, 180]"};
  return std::nullopt;
}

std::optional<ValidationError> validate_width(double width) {
  if (!std::isfinite(width) || width <= 0.0 || width > 180.0)
    return ValidationError{"width_deg", "width_deg must be within (0, 180]"};
  return std::nullopt;
}

std::optional<ValidationError> validate_range(double range) {
  if (!std::isfinite(range) || range <= 0.0 || range > kMaxRangeM)
    return ValidationError{"range_m", "range_m must be within (0, 100]"};
  return std::nullopt;
}

std::optional<ValidationError> validate_name(const std::string& name) {
  if (name.empty()) return ValidationError{"name", "name must not be empty"};
  if (name.size() > kMaxNameLength) return ValidationError{"name", "name must be at most 64 characters"};
  return std::nullopt;
}

}  // namespace

std::optional<ValidationError> validate(const ObjectSpec& spec) {
  if (auto e = validate_name(spec.name)) return e;
  if (spec.box.has_value() == spec.bearing_deg.has_value())
    return ValidationError{"box", "give exactly one of box and bearing_deg"};
  if (spec.box) {
    if (auto e = validate_box(*spec.box)) return e;
  } else if (auto e = validate_bearing(*spec.bearing_deg)) {
    return e;
  }
  if (auto e = validate_width(spec.width_deg)) return e;
  if (spec.range_m) return validate_range(*spec.range_m);
  return std::nullopt;
}

ObjectResult ObjectRegistry::add(const ObjectSpec& spec) {
  if (auto e = validate(spec)) return *e;
  std::lock_guard lk(mu_);
  SceneObject o;
  o.id = "obj-" + std::to_string(next_registered_++);
  o.name = spec.name;
  o.source = ObjectSource::registered;
  o.box = spec.box;
  o.bearing_deg = spec.bearing_deg;
  o.width_deg = spec.width_deg;
  o.range_m = spec.range_m;
  registered_.push_back(o);
  for (const auto& listed : ordered())
    if (listed.id == o.id) return listed;
  return o;
}

std::optional<SceneObject> ObjectRegistry::get(const std::string& id) const {
  std::lock_guard lk(mu_);
  for (const auto& o : ordered())
    if (o.id == id) return o;
  return std::nullopt;
}

std::optional<ObjectResult> ObjectRegistry::patch(const std::string& id, const ObjectPatch& p) {
  std::lock_guard lk(mu_);
  auto find = [&id](std::vector<SceneObject>& v) {
    return std::find_if(v.begin(), v.end(), [&id](const SceneObject& o) { return o.id == id; });
  };
  auto it = find(registered_);
  const bool detected = it == registered_.end();
  if (detected) {
    it = find(detected_);
    if (it == detected_.end()) return std::nullopt;
    if (p.box || p.bearing_deg || p.width_deg || p.range_m)
      return ObjectResult{ValidationError{"id", "a detected object can only be renamed"}};
  }
  if (p.box && p.bearing_deg) return ObjectResult{ValidationError{"box", "give at most one of box and bearing_deg"}};
  if (p.name)
    if (auto e = validate_name(*p.name)) return ObjectResult{*e};
  if (p.box)
    if (auto e = validate_box(*p.box)) return ObjectResult{*e};
  if (p.bearing_deg)
    if (auto e = validate_bearing(*p.bearing_deg)) return ObjectResult{*e};
  if (p.width_deg)
    if (auto e = validate_width(*p.width_deg)) return ObjectResult{*e};
  if (p.range_m)
    if (auto e = validate_range(*p.range_m)) return ObjectResult{*e};

  SceneObject& o = *it;
  if (p.name) o.name = *p.name;
  if (p.box) {
    o.box = p.box;
    o.bearing_deg.reset();
  }
  if (p.bearing_deg) {
    o.bearing_deg = p.bearing_deg;
    o.box.reset();
  }
  if (p.width_deg) o.width_deg = *p.width_deg;
  if (p.range_m) o.range_m = p.range_m;
  for (const auto& listed : ordered())
    if (listed.id == id) return ObjectResult{listed};
  return ObjectResult{o};
}

RemoveOutcome ObjectRegistry::remove(const std::string& id) {
  std::lock_guard lk(mu_);
  auto has = [&id](const SceneObject& o) { return o.id == id; };
  if (std::any_of(detected_.begin(), detected_.end(), has)) return RemoveOutcome::read_only;
  const auto it = std::find_if(registered_.begin(), registered_.end(), has);
  if (it == registered_.end()) return RemoveOutcome::not_found;
  registered_.erase(it);
  return RemoveOutcome::removed;
}

std::vector<SceneObject> ObjectRegistry::list() const {
  std::lock_guard lk(mu_);
  return ordered();
}

ObjectSnapshot ObjectRegistry::snapshot() const {
  std::lock_guard lk(mu_);
  return {ordered(), scene_size_};
}

void ObjectRegistry::set_detected(const std::vector<cv::Rect>& boxes, cv::Size scene) {
  std::lock_guard lk(mu_);
  scene_size_ = scene;
  std::vector<SceneObject> next;
  std::vector<bool> taken(detected_.size(), false);
  for (const cv::Rect& r : boxes) {
    const cv::Rect2f box(r);
    // Greedy best-overlap match keeps an object's id (and any name a client gave it).
    double best = kMatchIou;
    std::optional<std::size_t> match;
    for (std::size_t i = 0; i < detected_.size(); ++i) {
      const double v = taken[i] ? 0.0 : iou(box, *detected_[i].box);
      if (v >= best) {
        best = v;
        match = i;
      }
    }
    SceneObject o;
    if (match) {
      taken[*match] = true;
      o = detected_[*match];
    } else {
      o.id = "det-" + std::to_string(next_detected_++);
      o.name = "object " + o.id.substr(4);
      o.source = ObjectSource::detected;
    }
    o.box = box;
    next.push_back(std::move(o));
  }
  detected_ = std::move(next);
}

void ObjectRegistry::set_scene_hfov_deg(double deg) {
  std::lock_guard lk(mu_);
  scene_hfov_deg_ = deg;
}

void ObjectRegistry::set_scene_size(cv::Size scene) {
  std::lock_guard lk(mu_);
  scene_size_ = scene;
}

void ObjectRegistry::resolve(SceneObject& o) const {
  if (o.bearing_deg) {
    o.azimuth_deg = o.bearing_deg;
    o.azimuth_width_deg = o.width_deg;
    return;
  }
  o.azimuth_deg.reset();
  if (!scene_size_ || !o.box) return;
  const double half = scene_size_->width / 2.0;
  const double f = half / std::tan(scene_hfov_deg_ / 2.0 / kDegPerRad);
  const double left = std::atan((o.box->x - half) / f) * kDegPerRad;
  const double right = std::atan((o.box->x + o.box->width - half) / f) * kDegPerRad;
  o.azimuth_deg = (left + right) / 2.0;
  o.azimuth_width_deg = right - left;
}

std::vector<SceneObject> ObjectRegistry::ordered() const {
  std::vector<SceneObject> all = detected_;
  all.insert(all.end(), registered_.begin(), registered_.end());
  for (auto& o : all) resolve(o);
  // Left to right by direction; objects without one (boxes before any scene size) go last.
  std::stable_sort(all.begin(), all.end(), [](const SceneObject& a, const SceneObject& b) {
    if (a.azimuth_deg.has_value() != b.azimuth_deg.has_value()) return a.azimuth_deg.has_value();
    return a.azimuth_deg.value_or(0.0) < b.azimuth_deg.value_or(0.0);
  });
  for (std::size_t i = 0; i < all.size(); ++i) all[i].number = static_cast<int>(i) + 1;
  return all;
}

const char* to_string(ObjectSource s) {
  return s == ObjectSource::detected ? "detected" : "registered";
}

}  // namespace minder::core::attention
