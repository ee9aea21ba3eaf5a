#include <minder/server/record/device_view.hpp>

#include <cmath>
#include <limits>

#include <minder/server/control/control_loop.hpp>
#include <minder/server/stream_messages.hpp>

namespace minder::server {
using nlohmann::json;

namespace {

json opt(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }
std::optional<double> opt_double(const json& v) { return v.is_number() ? std::optional(v.get<double>()) : std::nullopt; }

json sonar_json(const std::optional<SonarNearest>& s) {
  if (!s) return nullptr;
  json out = json::array();
  for (const auto& r : *s) out.push_back(opt(r));
  return out;
}

std::optional<SonarNearest> sectors_of(const json& v) {
  if (!v.is_array() || v.size() != hw::kSectorCount) return std::nullopt;
  SonarNearest s{};
  for (std::size_t k = 0; k < s.size(); ++k) s[k] = opt_double(v[k]);
  return s;
}

// An infinite age (no scan yet) is recorded as null.
json laser_obstacles_json(const std::optional<core::control::LaserObstacleView>& v) {
  if (!v) return nullptr;
  return {{"sectors", sonar_json(v->sectors)}, {"age_s", std::isfinite(v->age_s) ? json(v->age_s) : json(nullptr)}};
}

std::optional<core::control::LaserObstacleView> laser_obstacles_of(const json& v) {
  if (!v.is_object()) return std::nullopt;
  const auto sectors = sectors_of(v.value("sectors", json()));
  if (!sectors) return std::nullopt;
  return core::control::LaserObstacleView{*sectors, opt_double(v.value("age_s", json())).value_or(std::numeric_limits<double>::infinity())};
}

json people_json(const std::optional<LaserPersons>& people) {
  if (!people) return nullptr;
  json out = json::array();
  for (const auto& p : *people)
    out.push_back({{"id", p.id},
                   {"bearing_deg", p.bearing_deg},
                   {"range_m", p.range_m},
                   {"person_id", p.person_id ? json(*p.person_id) : json(nullptr)},
                   {"role", to_string(p.role)},
                   {"in_doubt", p.in_doubt}});
  return out;
}

std::optional<LaserPersons> people_of(const json& v) {
  if (!v.is_array()) return std::nullopt;
  LaserPersons out;
  for (const auto& p : v) {
    if (!p.is_object()) continue;
    LaserPerson lp;
    lp.id = p.value("id", 0);
    lp.bearing_deg = p.value("bearing_deg", 0.0);
    lp.range_m = p.value("range_m", 0.0);
    if (const auto it = p.find("person_id"); it != p.end() && it->is_number_integer()) lp.person_id = it->get<std::int64_t>();
    const std::string role = p.value("role", "stranger");
    lp.role = role == "master" ? core::Role::master : role == "known" ? core::Role::known : core::Role::stranger;
    lp.in_doubt = p.value("in_doubt", false);
    out.push_back(lp);
  }
  return out;
}

}  // namespace

void RecordingDeviceView::note(const char* key, json value) {
  std::lock_guard lock(mu_);
  frame_[key].push_back(std::move(value));
}

json RecordingDeviceView::take_frame() {
  std::lock_guard lock(mu_);
  return std::exchange(frame_, json::object());
}

std::optional<std::string> RecordingDeviceView::link_fault() {
  auto f = live_->link_fault();
  note("fault", f ? json(*f) : json(nullptr));
  return f;
}

PanTilt RecordingDeviceView::ptz_position() {
  const auto p = live_->ptz_position();
  note("ptz", json::array({opt(p.pan_deg), opt(p.tilt_deg)}));
  return p;
}

DriveCommands RecordingDeviceView::commanded() {
  const auto c = live_->commanded();
  note("commanded", json::array({c.pan_dps, c.tilt_dps, c.left, c.right}));
  return c;
}

std::optional<LaserPersons> RecordingDeviceView::people_seen(std::optional<LaserPersons> latest) {
  auto seen = live_->people_seen(std::move(latest));
  note("people", people_json(seen));
  return seen;
}

void RecordingDeviceView::safe_stop(const std::string& why) {
  note("safe_stop", why);
  live_->safe_stop(why);
}

std::optional<double> RecordingDeviceView::aim_laser(std::optional<double> bearing_deg) {
  const auto d = live_->aim_laser(bearing_deg);
  note("laser", opt(d));
  return d;
}

bool RecordingDeviceView::laser_stale(std::chrono::milliseconds limit) {
  const bool s = live_->laser_stale(limit);
  note("stale", s);
  return s;
}

std::optional<core::control::LaserObstacleView> RecordingDeviceView::laser_obstacles(
    const std::optional<core::control::PolarPoint>& followed, const std::vector<core::control::PolarPoint>& others,
    const core::control::LaserObstacleParams& p) {
  auto v = live_->laser_obstacles(followed, others, p);
  note("laser_obstacles", laser_obstacles_json(v));
  return v;
}

std::optional<SonarNearest> RecordingDeviceView::sonar_nearest() {
  auto s = live_->sonar_nearest();
  note("sonar", sonar_json(s));
  return s;
}

void ReplayDeviceView::set_frame(const json& view) {
  std::lock_guard lock(mu_);
  frame_ = view.is_object() ? view : json::object();
  used_.clear();
}

std::uint64_t ReplayDeviceView::divergences() const {
  std::lock_guard lock(mu_);
  return divergences_;
}

std::size_t ReplayDeviceView::stalls() const {
  std::lock_guard lock(mu_);
  std::size_t n = 0;
  if (const auto it = frame_.find("safe_stop"); it != frame_.end() && it->is_array())
    for (const auto& why : *it) n += why.is_string() && why.get<std::string>() == kPerceptionStall ? 1 : 0;
  return n;
}

std::optional<json> ReplayDeviceView::next(const char* key) {
  std::lock_guard lock(mu_);
  auto& i = used_[key];
  const auto it = frame_.find(key);
  if (it == frame_.end() || !it->is_array() || i >= it->size()) {
    ++divergences_;
    return std::nullopt;
  }
  return (*it)[i++];
}

std::optional<std::string> ReplayDeviceView::link_fault() {
  const auto v = next("fault");
  return v && v->is_string() ? std::optional(v->get<std::string>()) : std::nullopt;
}

PanTilt ReplayDeviceView::ptz_position() {
  const auto v = next("ptz");
  if (!v || !v->is_array() || v->size() != 2) return {};
  return {opt_double((*v)[0]), opt_double((*v)[1])};
}

DriveCommands ReplayDeviceView::commanded() {
  const auto v = next("commanded");
  if (!v || !v->is_array() || v->size() != 4) return {};
  const auto num = [&](std::size_t i) { return opt_double((*v)[i]).value_or(0.0); };
  return {num(0), num(1), num(2), num(3)};
}

std::optional<double> ReplayDeviceView::aim_laser(std::optional<double>) {
  const auto v = next("laser");
  return v ? opt_double(*v) : std::nullopt;
}

bool ReplayDeviceView::laser_stale(std::chrono::milliseconds) {
  const auto v = next("stale");
  return v && v->is_boolean() && v->get<bool>();
}

std::optional<SonarNearest> ReplayDeviceView::sonar_nearest() {
  const auto v = next("sonar");
  return v ? sectors_of(*v) : std::nullopt;
}

std::optional<core::control::LaserObstacleView> ReplayDeviceView::laser_obstacles(
    const std::optional<core::control::PolarPoint>&, const std::vector<core::control::PolarPoint>&,
    const core::control::LaserObstacleParams&) {
  {
    // A recording from a control loop that never asked has no such key: the laser told it nothing
    // about obstacles, and the replay is told the same.
    std::lock_guard lock(mu_);
    if (!frame_.contains("laser_obstacles")) return std::nullopt;
  }
  const auto v = next("laser_obstacles");
  return v ? laser_obstacles_of(*v) : std::nullopt;
}

std::optional<LaserPersons> ReplayDeviceView::people_seen(std::optional<LaserPersons>) {
  const auto v = next("people");
  return v ? people_of(*v) : std::nullopt;
}

}  // namespace minder::server
