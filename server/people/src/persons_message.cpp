#include <minder/server/people/persons_message.hpp>

#include <minder/server/stream_messages.hpp>

#include <cmath>
#include <numbers>

namespace minder::server {
namespace {

using nlohmann::json;

double cm(double m) { return std::round(m * 100.0) / 100.0; }
double milli(double v) { return std::round(v * 1000.0) / 1000.0; }

json identity_json(const PersonIdentityState& s, bool in_doubt, double now_s) {
  if (!s.identity) return nullptr;
  const auto& i = *s.identity;
  return {{"person_id", i.person_id},
          {"name", i.name},
          {"role", to_string(i.role)},
          {"share", milli(i.share)},
          {"source", s.confirmed_now ? "face" : s.body_confirmed_now ? "body" : "held"},
          {"in_doubt", in_doubt},
          {"held_s", std::round(std::max(0.0, now_s - s.confirmed_t) * 10.0) / 10.0}};
}

json person_json(const core::people::PersonTrack& p, const PersonIdentities& ids, const IdentityDoubt* doubt, double now_s) {
  const Eigen::Matrix2d pos = p.covariance.topLeftCorner<2, 2>();
  const auto* s = ids.find(p.id);
  return {{"id", p.id},
          {"position", {cm(p.position.x()), cm(p.position.y())}},
          {"velocity", {cm(p.velocity.x()), cm(p.velocity.y())}},
          {"covariance", {{milli(pos(0, 0)), milli(pos(0, 1))}, {milli(pos(1, 0)), milli(pos(1, 1))}}},
          {"position_sd_m", milli(std::sqrt(std::max(0.0, pos.trace() / 2.0)))},
          {"range_m", cm(p.position.norm())},
          {"bearing_deg", std::round(bearing_deg_of(p.position) * 10.0) / 10.0},
          {"legs_seen", p.legs_seen},
          {"face_track", s && s->face_track ? json(*s->face_track) : json(nullptr)},
          {"identity", s ? identity_json(*s, doubt && doubt->in_doubt(p.id), now_s) : json(nullptr)}};
}

}  // namespace

json persons_message(const PersonsFrame& f) {
  constexpr double kDeg = 180.0 / std::numbers::pi;
  json persons = json::array();
  for (const auto& p : *f.people) persons.push_back(person_json(p, *f.identities, f.doubt, f.now_s));
  json legs = json::array();
  for (const auto& l : *f.legs) legs.push_back({cm(l.x()), cm(l.y())});
  json ranges = json::array();
  for (const auto& r : f.scan->ranges_m) ranges.push_back(r ? json(cm(*r)) : json(nullptr));
  return {{"type", "persons"},
          {"seq", f.seq},
          {"t", f.t},
          {"enabled", true},
          {"laser", f.laser},
          {"persons", persons},
          {"legs", legs},
          {"scan",
           {{"seq", f.scan_seq},
            {"t", f.scan_t},
            {"angle_min_deg", f.scan->angle_min_rad * kDeg},
            {"angle_increment_deg", f.scan->angle_increment_rad * kDeg},
            {"ranges_m", ranges}}}};
}

json no_persons_message(bool tracking) {
  return {{"type", "persons"}, {"seq", 0},           {"t", 0.0},         {"enabled", tracking},
          {"laser", nullptr},  {"persons", json::array()}, {"legs", json::array()}, {"scan", nullptr}};
}

}  // namespace minder::server
