#include <minder/core/people/person_tracker.hpp>

#include <minder/core/track/assignment.hpp>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>

namespace minder::core::people {

PersonTracker::PersonTracker(PersonTrackerParams params)
    : params_(std::move(params)), free_space_(params_.free_space) {}

std::vector<PersonTrack> PersonTracker::people() const {
  std::vector<PersonTrack> out;
  for (const auto& t : tracks_)
    if (t.state == TrackState::confirmed) out.push_back(t);
  return out;
}

void PersonTracker::update(const PlanarScan& scan, const std::optional<Pose2>& sensor_pose) {
  if (last_t_s_ && scan.t_s <= *last_t_s_) return;
  predict(last_t_s_ ? scan.t_s - *last_t_s_ : 0.0);
  last_t_s_ = scan.t_s;

  const Pose2 sensor = sensor_pose.value_or(Pose2{});
  auto& legs = legs_;
  legs.clear();
  for (const auto& d : detect_legs(scan, params_.segmentation, params_.legs)) legs.push_back(sensor.to_fixed(d.position));

  // Free-space evidence needs the fixed frame: without odometry the places of earlier scans
  // cannot be found again.
  std::vector<bool> moved_in(legs.size(), false);
  if (sensor_pose)
    for (std::size_t i = 0; i < legs.size(); ++i) moved_in[i] = free_space_.seen_through(legs[i]) >= params_.free_views;

  std::vector<std::vector<std::size_t>> taken(tracks_.size());
  std::vector<bool> used(legs.size(), false);
  associate(legs, taken, used);
  for (std::size_t k = 0; k < tracks_.size(); ++k) {
    auto& t = tracks_[k];
    ++t.scans;
    t.legs_seen = static_cast<int>(taken[k].size());
    if (taken[k].empty()) {
      ++t.misses;
      continue;
    }
    t.misses = 0;
    std::vector<Eigen::Vector2d> at;
    bool in_free_space = false;
    for (const std::size_t i : taken[k]) {
      at.push_back(legs[i]);
      in_free_space = in_free_space || moved_in[i];
    }
    correct(t, at);
    ++t.hits;
    t.free_hits += in_free_space;
    t.last_seen_s = scan.t_s;
  }
  start_tracks(legs, used, moved_in, scan.t_s);
  manage(scan.t_s, sensor_pose.has_value());
  if (sensor_pose) free_space_.add(scan, *sensor_pose);
}

void PersonTracker::predict(double dt) {
  if (dt <= 0.0) return;
  Eigen::Matrix4d F = Eigen::Matrix4d::Identity();
  F(0, 2) = F(1, 3) = dt;
  // Discrete white-noise acceleration, per axis [dt^3/3, dt^2/2; dt^2/2, dt] * density.
  const double q = params_.accel_noise;
  Eigen::Matrix4d Q = Eigen::Matrix4d::Zero();
  Q(0, 0) = Q(1, 1) = q * dt * dt * dt / 3.0;
  Q(0, 2) = Q(2, 0) = Q(1, 3) = Q(3, 1) = q * dt * dt / 2.0;
  Q(2, 2) = Q(3, 3) = q * dt;
  for (auto& t : tracks_) {
    Eigen::Vector4d x;
    x << t.position, t.velocity;
    x = F * x;
    t.position = x.head<2>();
    t.velocity = x.tail<2>();
    t.covariance = F * t.covariance * F.transpose() + Q;
  }
}

void PersonTracker::associate(const std::vector<Eigen::Vector2d>& legs, std::vector<std::vector<std::size_t>>& taken,
                              std::vector<bool>& used) const {
  if (legs.empty() || tracks_.empty()) return;
  constexpr double kGated = std::numeric_limits<double>::infinity();
  // Columns 2k and 2k+1 are track k's two leg slots.
  std::vector<std::vector<double>> cost(legs.size(), std::vector<double>(2 * tracks_.size(), kGated));
  for (std::size_t k = 0; k < tracks_.size(); ++k) {
    const auto& t = tracks_[k];
    const double spread = std::sqrt(std::max(t.covariance(0, 0), t.covariance(1, 1)));
    const double gate = std::min(params_.max_gate_m, params_.leg_gate_m + 2.0 * spread);
    for (std::size_t i = 0; i < legs.size(); ++i) {
      const double d = (legs[i] - t.position).norm();
      if (d > gate) continue;
      cost[i][2 * k] = d;
      cost[i][2 * k + 1] = d + params_.second_leg_cost_m;
    }
  }
  const auto rows = track::assign(cost, std::numeric_limits<double>::max());
  for (std::size_t i = 0; i < legs.size(); ++i) {
    if (!rows[i]) continue;
    taken[static_cast<std::size_t>(*rows[i] / 2)].push_back(i);
    used[i] = true;
  }
}

void PersonTracker::correct(PersonTrack& t, const std::vector<Eigen::Vector2d>& legs) const {
  Eigen::Vector2d z{0.0, 0.0};
  for (const auto& l : legs) z += l;
  z /= static_cast<double>(legs.size());
  const double sd = legs.size() >= 2 ? params_.pair_sd_m : params_.single_sd_m;
  Eigen::Matrix<double, 2, 4> H = Eigen::Matrix<double, 2, 4>::Zero();
  H(0, 0) = H(1, 1) = 1.0;
  const Eigen::Matrix2d S = H * t.covariance * H.transpose() + Eigen::Matrix2d::Identity() * sd * sd;
  const Eigen::Matrix<double, 4, 2> K = t.covariance * H.transpose() * S.inverse();
  Eigen::Vector4d x;
  x << t.position, t.velocity;
  x += K * (z - t.position);
  t.position = x.head<2>();
  t.velocity = x.tail<2>();
  t.covariance = (Eigen::Matrix4d::Identity() - K * H) * t.covariance;
}

void PersonTracker::start_tracks(const std::vector<Eigen::Vector2d>& legs, const std::vector<bool>& used,
                                 const std::vector<bool>& moved_in, double t_s) {
  std::vector<std::size_t> free;
  for (std::size_t i = 0; i < legs.size(); ++i)
    if (!used[i]) free.push_back(i);
  // Closest pairs first; a leg without a partner starts a person of its own (the other leg may
  // be hidden behind it).
  std::vector<std::pair<double, std::pair<std::size_t, std::size_t>>> pairs;
  for (std::size_t a = 0; a < free.size(); ++a)
    for (std::size_t b = a + 1; b < free.size(); ++b) {
      const double d = (legs[free[a]] - legs[free[b]]).norm();
      if (d <= params_.pair_max_m) pairs.push_back({d, {free[a], free[b]}});
    }
  std::sort(pairs.begin(), pairs.end());
  std::vector<bool> paired(legs.size(), false);
  const auto birth = [&](std::vector<Eigen::Vector2d> at, bool in_free_space) {
    PersonTrack t;
    t.id = next_id_++;
    t.covariance = Eigen::Matrix4d::Zero();
    const double sd = at.size() >= 2 ? params_.pair_sd_m : params_.single_sd_m;
    t.covariance(0, 0) = t.covariance(1, 1) = sd * sd;
    t.covariance(2, 2) = t.covariance(3, 3) = params_.initial_speed_sd * params_.initial_speed_sd;
    for (const auto& p : at) t.position += p;
    t.position /= static_cast<double>(at.size());
    t.origin = t.position;
    t.hits = t.scans = 1;
    t.free_hits = in_free_space;
    t.legs_seen = static_cast<int>(at.size());
    t.last_seen_s = t_s;
    tracks_.push_back(t);
  };
  for (const auto& [d, ab] : pairs) {
    if (paired[ab.first] || paired[ab.second]) continue;
    paired[ab.first] = paired[ab.second] = true;
    birth({legs[ab.first], legs[ab.second]}, moved_in[ab.first] || moved_in[ab.second]);
  }
  for (const std::size_t i : free)
    if (!paired[i]) birth({legs[i]}, moved_in[i]);
}

void PersonTracker::manage(double t_s, bool fixed_frame_known) {
  const auto no_static_object = [&](const PersonTrack& t) {
    return !fixed_frame_known || (t.position - t.origin).norm() >= params_.min_travel_m ||
           t.free_hits >= params_.free_hits;
  };
  for (auto& t : tracks_)
    if (t.state == TrackState::tentative && t.hits >= params_.confirm_hits && no_static_object(t))
      t.state = TrackState::confirmed;
  const auto dead = [&](const PersonTrack& t) {
    if (t.state == TrackState::tentative) return t.misses >= params_.tentative_misses;
    return t_s - t.last_seen_s > params_.max_coast_s;
  };
  tracks_.erase(std::remove_if(tracks_.begin(), tracks_.end(), dead), tracks_.end());
  // Two tracks close together and moving alike are one person seen twice: the confirmed one (or
  // the one seen more often) stays. People passing each other closely move differently, so both
  // of their tracks stay.
  const auto better = [](const PersonTrack& a, const PersonTrack& b) {
    if (a.state != b.state) return a.state == TrackState::confirmed;
    return a.hits > b.hits;
  };
  std::vector<bool> drop(tracks_.size(), false);
  for (std::size_t a = 0; a < tracks_.size(); ++a)
    for (std::size_t b = a + 1; b < tracks_.size(); ++b) {
      const auto &ta = tracks_[a], &tb = tracks_[b];
      if (drop[a] || drop[b] || (ta.position - tb.position).norm() > params_.duplicate_m) continue;
      const bool both_confirmed = ta.state == TrackState::confirmed && tb.state == TrackState::confirmed;
      if (both_confirmed && (ta.velocity - tb.velocity).norm() > params_.duplicate_speed_mps) continue;
      drop[better(ta, tb) ? b : a] = true;
    }
  std::vector<PersonTrack> kept;
  for (std::size_t k = 0; k < tracks_.size(); ++k)
    if (!drop[k]) kept.push_back(std::move(tracks_[k]));
  tracks_ = std::move(kept);
}

}  // namespace minder::core::people
