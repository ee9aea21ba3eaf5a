#include <minder/server/people/person_identities.hpp>

#include <minder/core/people/camera_bearing.hpp>
#include <minder/server/people/body_evidence.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <tuple>

namespace minder::server {

double face_bearing_deg(const cv::Rect2f& box, int frame_width, double hfov_deg, double pan_deg) {
  return core::people::camera_bearing_deg(box.x + box.width / 2.0, frame_width, hfov_deg, pan_deg);
}

double face_range_m(const cv::Rect2f& box, int frame_width, double hfov_deg, double face_width_m) {
  return core::people::camera_range_m(box.width, frame_width, hfov_deg, face_width_m);
}

double bearing_deg_of(const Eigen::Vector2d& p) { return std::atan2(p.y(), p.x()) * 180.0 / std::numbers::pi; }

namespace {

double bearing_gap_deg(double a, double b) {
  double d = std::fmod(std::abs(a - b), 360.0);
  return d > 180.0 ? 360.0 - d : d;
}

// The camera and the laser sit a few decimetres apart on the robot; the ratio gate is loose
// enough for that and for faces a little wider or narrower than the nominal one.
bool ranges_agree(const std::optional<double>& face_m, const Eigen::Vector2d& person, double ratio_max) {
  const double laser_m = person.norm();
  if (!face_m || *face_m <= 0.0 || laser_m <= 0.0) return true;
  return std::max(*face_m, laser_m) <= ratio_max * std::min(*face_m, laser_m);
}

}  // namespace

void PersonIdentities::on_faces(const std::vector<PersonAt>& people, const std::vector<FaceSighting>& faces, double t) {
  for (auto& [id, s] : states_) s.face_track.reset(), s.confirmed_now = false;
  for (const auto& p : people) {
    const auto [it, born] = states_.try_emplace(p.id);
    if (born) it->second.born_at = p.position;
    it->second.position = p.position;
  }
  // Closest bearings first, one to one, among the pairs whose ranges agree: a nearer person
  // hides a further one at the same bearing, and when the laser misses the nearer one's legs
  // the face must not go to the person behind.
  std::vector<std::tuple<double, std::size_t, std::size_t>> pairs;
  for (std::size_t f = 0; f < faces.size(); ++f)
    for (std::size_t p = 0; p < people.size(); ++p)
      if (const double gap = bearing_gap_deg(faces[f].bearing_deg, bearing_deg_of(people[p].position));
          gap <= params_.gate_deg && ranges_agree(faces[f].range_m, people[p].position, params_.range_ratio_max))
        pairs.emplace_back(gap, f, p);
  std::sort(pairs.begin(), pairs.end());
  // A face within the gate of several people could be any of them (one seen over another's
  // shoulder): it is paired, but gives and takes no identity.
  std::vector<int> people_near(faces.size(), 0);
  for (const auto& [gap, f, p] : pairs) ++people_near[f];
  std::set<std::size_t> faces_taken, people_taken;
  for (const auto& [gap, f, p] : pairs) {
    if (faces_taken.count(f) || people_taken.count(p)) continue;
    faces_taken.insert(f), people_taken.insert(p);
    auto& s = states_[people[p].id];
    s.face_track = faces[f].track_id;
    if (people_near[f] > 1) continue;
    if (const auto& who = faces[f].identity) {
      // One body per identity: whoever held it before no longer does.
      for (auto& [id, other] : states_)
        if (id != people[p].id && other.identity && other.identity->person_id == who->person_id) other.identity.reset();
      s.identity = *who;
      named_[who->person_id] = *who;
      lost_.erase(who->person_id);
      s.confirmed_t = t;
      s.confirmed_now = true;
    } else if (faces[f].stranger_votes >= params_.stranger_votes) {
      lose(people[p].id, s);
    }
  }
}

void PersonIdentities::on_bodies(const std::vector<PersonAt>& people, const std::vector<BodyClaim>& claims, double t) {
  for (auto& [id, s] : states_) s.body_confirmed_now = false, s.body_seen_elsewhere = false;
  std::set<int> taken;
  for (const auto& claim : claims) {
    const auto fits = [&](const PersonAt& p) {  // a person the body could be
      return bearing_gap_deg(claim.bearing_deg, bearing_deg_of(p.position)) <= params_.gate_deg;
    };
    // A body several people could be (one passing before another) is, like such a face, evidence
    // for none of them: it gives, confirms and takes no identity.
    if (std::count_if(people.begin(), people.end(), fits) > 1) continue;
    // The nearest bearing among the people no face is paired with: a face is better evidence.
    const PersonAt* best = nullptr;
    double best_gap = params_.gate_deg;
    for (const auto& p : people)
      if (const auto it = states_.find(p.id); it != states_.end() && !it->second.face_track && !taken.count(p.id) && fits(p))
        if (const double gap = bearing_gap_deg(claim.bearing_deg, bearing_deg_of(p.position)); gap <= best_gap)
          best = &p, best_gap = gap;
    if (!best) continue;
    taken.insert(best->id);
    auto& s = states_[best->id];
    if (s.identity && s.identity->person_id == claim.person_id) {
      s.confirmed_t = t, s.body_confirmed_now = true;
      continue;
    }
    PersonIdentityState* holder = nullptr;  // whoever else carries the claimed identity
    for (auto& [id, other] : states_)
      if (id != best->id && other.identity && other.identity->person_id == claim.person_id) holder = &other;
    if (s.identity) {
      lose(best->id, s);
    } else if (!holder && may_take_back(best->id, claim.person_id)) {
      s.identity = named_.at(claim.person_id);
      lost_.erase(claim.person_id);
      s.confirmed_t = t, s.body_confirmed_now = true;
    }
    // The identity's body is where its carrier is not: unless a face shows it on the carrier now,
    // the carrier's track may have passed to someone else.
    if (holder && !holder->confirmed_now) holder->body_seen_elsewhere = true;
  }
}

void PersonIdentities::retain(const std::vector<int>& person_ids, double t) {
  const std::set<int> live(person_ids.begin(), person_ids.end());
  // Every identity lost first, while everyone's last position is still known.
  for (auto& [id, s] : states_)
    if (!live.count(id) || (s.identity && t - s.confirmed_t > params_.identity_hold_s)) lose(id, s);
  std::erase_if(states_, [&](const auto& e) { return !live.count(e.first); });
}

void PersonIdentities::lose(int person, PersonIdentityState& s) {
  if (!s.identity) return;
  Lost lost{person, states_.empty() ? person : states_.rbegin()->first, s.position, {}};
  for (const auto& [id, other] : states_)
    if (id != person) lost.others.push_back(other.position);
  lost_[s.identity->person_id] = std::move(lost);
  s.identity.reset();
}

bool PersonIdentities::may_take_back(int person, std::int64_t identity) const {
  const auto it = lost_.find(identity);
  const auto state = states_.find(person);
  if (it == lost_.end() || !named_.count(identity) || state == states_.end()) return false;
  const Lost& lost = it->second;
  if (person == lost.carrier) return true;
  if (person <= lost.newest_then) return false;
  // Born nearer where the carrier was last than where anyone else was then: a track re-born
  // where another person stood is that person again.
  const double from_carrier = (state->second.born_at - lost.where).norm();
  return std::none_of(lost.others.begin(), lost.others.end(),
                      [&](const Eigen::Vector2d& q) { return (state->second.born_at - q).norm() <= from_carrier; });
}

const PersonIdentityState* PersonIdentities::find(int person_id) const {
  const auto it = states_.find(person_id);
  return it == states_.end() ? nullptr : &it->second;
}

}  // namespace minder::server
