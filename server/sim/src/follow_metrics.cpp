#include <minder/server/sim/follow_metrics.hpp>
#include <minder/server/sim/sim_frame_source.hpp>

#include <cmath>
#include <numbers>

namespace minder::server::sim {
namespace {

constexpr double kRad = std::numbers::pi / 180.0;

// Whether person p's face is drawn facing the camera (the renderer's rule).
bool faces_robot(const World& w, const Person& p) {
  const double toward = std::atan2(w.robot().y - p.y, w.robot().x - p.x) / kRad;
  double off = std::fmod(std::abs(p.facing_deg - toward) + 360.0, 360.0);
  return std::min(off, 360.0 - off) <= 100.0;
}

}  // namespace

bool FollowMetrics::whole_face_inside(const Projection& face) const {
  const double half = kFaceCropM * kFaceBoxShareOfCrop * face.pixels_per_m / 2.0;
  return face.u - half >= 0 && face.u + half <= camera_.width && face.v - half >= 0 && face.v + half <= camera_.height;
}

std::optional<std::size_t> FollowMetrics::person_in(const World& w, const HeadPose& head, const cv::Rect2f& box) const {
  std::optional<std::size_t> best;
  double best_d = 0.0;
  const double cx = box.x + box.width / 2.0, cy = box.y + box.height / 2.0;
  for (std::size_t i = 0; i < w.people().size(); ++i) {
    const Person& p = w.people()[i];
    if (!w.present(p)) continue;
    const auto f = project(w, head, p.x, p.y, face_centre_height(p), camera_);
    if (!f) continue;
    const double d = std::hypot(f->u - cx, f->v - cy);
    if (d > std::max(box.width, box.height) * 0.75) continue;
    // A face drawn over by someone nearer is not in any box, however close its projection
    // comes to the box's centre (a stranger passing behind the master).
    if (hidden(w, head, i, *f)) continue;
    // The nearest person wins a tie: they hide the one behind.
    if (!best || d < best_d - 1e-9 || (std::abs(d - best_d) < 1e-9 && w.distance_to(p) < w.distance_to(w.people()[*best])))
      best = i, best_d = d;
  }
  return best;
}

bool FollowMetrics::hidden(const World& w, const HeadPose& head, std::size_t i, const Projection& face) const {
  const double depth = w.distance_to(w.people()[i]);
  for (std::size_t j = 0; j < w.people().size(); ++j) {
    const Person& q = w.people()[j];
    // The renderer's order: far to near by distance from the robot, nothing closer than 0.2 m.
    if (j == i || !w.present(q) || !(w.distance_to(q) < depth)) continue;
    const auto f = project(w, head, q.x, q.y, face_centre_height(q), camera_);
    if (f && f->depth_m >= 0.2 && silhouette(q, *f).covers(face.u, face.v)) return true;
  }
  return false;
}

std::optional<std::size_t> FollowMetrics::person_at(const World& w, double bearing_deg, double range_m) const {
  // The laser's ranges start at the robot's front edge, along rays from its centre.
  constexpr double kSameBodyM = 0.6;
  const double a = (w.robot().heading_deg + bearing_deg) * kRad, r = range_m + w.params().robot_half_m;
  const double x = w.robot().x + r * std::cos(a), y = w.robot().y + r * std::sin(a);
  std::optional<std::size_t> best;
  double best_d = kSameBodyM;
  for (std::size_t i = 0; i < w.people().size(); ++i) {
    const Person& p = w.people()[i];
    if (!w.present(p)) continue;
    if (const double d = std::hypot(p.x - x, p.y - y); d < best_d) best = i, best_d = d;
  }
  return best;
}

void FollowMetrics::observe(const World& w, const HeadPose& head, const core::FrameResult& r, const nlohmann::json& control,
                            double dt) {
  t_ = w.time();
  std::optional<std::size_t> master;
  for (std::size_t i = 0; i < w.people().size(); ++i)
    if (w.people()[i].master) master = i;
  if (!master) return;
  const Person& m = w.people()[*master];
  if (!in_view_t_ && w.present(m) && faces_robot(w, m)) {
    // In view: the camera shows the whole face, as the renderer draws it. A face cut by the
    // image edge or drawn over by a nearer person cannot be recognised, and the robot cannot be
    // late for it (the projection of its centre alone would count both).
    const auto f = project(w, head, m.x, m.y, face_centre_height(m), camera_);
    if (f && whole_face_inside(*f) && !hidden(w, head, *master, *f)) in_view_t_ = t_;
  }
  if (!first_identity_t_)
    for (const auto& tr : r.tracks)
      if (tr.state != core::TrackState::lost && tr.identity.role == core::Role::master && person_in(w, head, tr.box) == master)
        first_identity_t_ = t_;

  std::optional<std::size_t> target;
  bool has_target = false;
  if (control.contains("target_person") && control["target_person"].is_object()) {
    has_target = true;
    target = person_at(w, control["target_person"].value("bearing_deg", 0.0), control["target_person"].value("range_m", 0.0));
  } else if (control.contains("target_track") && control["target_track"].is_number_integer()) {
    const int id = control["target_track"].get<int>();
    for (const auto& tr : r.tracks)
      if (tr.id == id) {
        has_target = true;
        target = person_in(w, head, tr.box);
      }
  }
  if (has_target && target && target != master) wrong_s_ += dt;
  if (first_identity_t_) {
    after_s_ += dt;
    const double d = w.distance_to(m);
    if (d >= 0.6 && d <= 1.2) in_band_s_ += dt;
    if (faces_robot(w, m)) facing_s_ += dt;
    distance_sum_ += d, ++distance_n_;
    if (!has_target || target != master) lost_s_ += dt;
  }
  if (control.contains("ptz")) {
    pan_.add(control["ptz"].value("pan_speed", 0.0));
    tilt_.add(control["ptz"].value("tilt_speed", 0.0));
  }
  if (control.contains("wheels")) {
    const double l = control["wheels"].value("left", 0.0), rr = control["wheels"].value("right", 0.0);
    linear_.add((l + rr) / 2.0);
    turn_.add(rr - l);
  }
}

nlohmann::json FollowMetrics::summary(std::size_t collisions, std::uint64_t e_stops) const {
  const double minutes = std::max(t_, 1e-9) / 60.0;
  const auto opt = [](bool ok, double v) { return ok ? nlohmann::json(v) : nlohmann::json(nullptr); };
  return {{"time_to_first_identity_ms",
           opt(first_identity_t_ && in_view_t_, first_identity_t_ && in_view_t_ ? (*first_identity_t_ - *in_view_t_) * 1000.0 : 0.0)},
          {"time_in_band", opt(after_s_ > 0, after_s_ > 0 ? in_band_s_ / after_s_ : 0.0)},
          {"mean_distance_cm", opt(distance_n_ > 0, distance_n_ ? distance_sum_ / static_cast<double>(distance_n_) * 100.0 : 0.0)},
          {"target_lost_s", lost_s_},
          {"master_facing_share", opt(after_s_ > 0, after_s_ > 0 ? facing_s_ / after_s_ : 0.0)},
          {"followed_wrong_person_s", wrong_s_},
          {"collisions", collisions},
          {"ptz_direction_reversals_per_min", (pan_.count() + tilt_.count()) / minutes},
          {"wheel_direction_reversals_per_min", (linear_.count() + turn_.count()) / minutes},
          {"e_stops", e_stops}};
}

}  // namespace minder::server::sim
