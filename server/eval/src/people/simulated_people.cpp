#include <minder/eval/people/simulated_people.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <random>

namespace minder::core::people {

SimulatedLaser urg04lx() {
  constexpr double kStep = 360.0 / 1024.0;
  return {"urg04lx", (44 - 384) * kStep, (725 - 384) * kStep, kStep, 5.6, 10.0, 0.01};
}

SimulatedLaser lms200() { return {"lms200", -90.0, 90.0, 0.5, 8.0, 5.0, 0.01}; }

namespace {

// The room around the scanner, which stands at the origin looking along +x.
constexpr double kRoomXMin = -1.5, kRoomXMax = 7.5, kRoomYMin = -4.5, kRoomYMax = 4.5;
constexpr double kSimStep = 0.02;  // seconds per motion step
constexpr double kLegSpread = 0.09; // half the lateral distance between the legs
constexpr double kStride = 1.3;     // metres per gait cycle

struct Walker {
  Eigen::Vector2d position, heading{1.0, 0.0};
  std::vector<Eigen::Vector2d> route;  // fixed waypoints to cycle through; empty = random
  std::size_t next = 0;
  Eigen::Vector2d target;
  double speed = 1.0, pause_s = 0.0, phase = 0.0, leg_radius = 0.06;
  bool walking = true;
};

Eigen::Vector2d random_point(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> x(0.8, 5.5), y(-3.2, 3.2);
  return {x(rng), y(rng)};
}

void step(Walker& w, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  if (w.pause_s > 0.0) {
    w.pause_s -= kSimStep;
    w.walking = false;
    return;
  }
  w.walking = true;
  const Eigen::Vector2d to = w.target - w.position;
  if (to.norm() < 0.15) {
    if (!w.route.empty()) {
      w.next = (w.next + 1) % w.route.size();
      w.target = w.route[w.next];
    } else {
      w.target = random_point(rng);
      w.speed = 0.6 + 0.8 * u(rng);
      if (u(rng) < 0.3) w.pause_s = 1.0 + 2.0 * u(rng);
    }
    return;
  }
  // Turn towards the target smoothly (at most ~3 rad/s), as walkers do.
  const double want = std::atan2(to.y(), to.x()), have = std::atan2(w.heading.y(), w.heading.x());
  double turn = std::remainder(want - have, 2.0 * std::numbers::pi);
  turn = std::clamp(turn, -3.0 * kSimStep, 3.0 * kSimStep);
  w.heading = Eigen::Vector2d(std::cos(have + turn), std::sin(have + turn));
  w.position += w.heading * w.speed * kSimStep;
  w.phase += 2.0 * std::numbers::pi * w.speed / kStride * kSimStep;
}

std::vector<SimulatedPeopleScene::Circle> legs_of(const Walker& w, int person) {
  const Eigen::Vector2d side{-w.heading.y(), w.heading.x()};
  const double swing = w.walking ? 0.25 * std::min(w.speed / 1.2, 1.0) * std::sin(w.phase) : 0.0;
  return {{{w.position + kLegSpread * side + swing * w.heading, w.leg_radius}, person},
          {{w.position - kLegSpread * side - swing * w.heading, w.leg_radius}, person}};
}

std::optional<double> hit(const Eigen::Vector2d& dir, const Cylinder& c) {
  const double b = dir.dot(c.centre);
  const double disc = b * b - (c.centre.squaredNorm() - c.radius * c.radius);
  if (disc < 0.0) return std::nullopt;
  const double t = b - std::sqrt(disc);
  return t > 0.0 ? std::optional<double>(t) : std::nullopt;
}

double hit_room(const Eigen::Vector2d& dir) {
  double best = std::numeric_limits<double>::infinity();
  if (dir.x() > 0) best = std::min(best, kRoomXMax / dir.x());
  if (dir.x() < 0) best = std::min(best, kRoomXMin / dir.x());
  if (dir.y() > 0) best = std::min(best, kRoomYMax / dir.y());
  if (dir.y() < 0) best = std::min(best, kRoomYMin / dir.y());
  return best;
}

std::size_t beams_of(const SimulatedLaser& laser) {
  return static_cast<std::size_t>(std::lround((laser.angle_max_deg - laser.angle_min_deg) / laser.increment_deg)) + 1;
}

PlanarScan empty_scan(const SimulatedLaser& laser, double t_s) {
  PlanarScan scan;
  scan.t_s = t_s;
  scan.angle_min_rad = laser.angle_min_deg * std::numbers::pi / 180.0;
  scan.angle_increment_rad = laser.increment_deg * std::numbers::pi / 180.0;
  return scan;
}

void add_furniture(std::vector<SimulatedPeopleScene::Circle>& out, std::mt19937_64& rng, double w, double d,
                   double radius) {
  std::uniform_real_distribution<double> x(1.0, 5.5), y(-3.0, 3.0), yaw(0.0, std::numbers::pi);
  const Eigen::Vector2d c{x(rng), y(rng)};
  const double a = yaw(rng);
  const Eigen::Vector2d u{std::cos(a), std::sin(a)}, v{-std::sin(a), std::cos(a)};
  for (const double su : {-0.5, 0.5})
    for (const double sv : {-0.5, 0.5}) out.push_back({{c + su * w * u + sv * d * v, radius}, -1});
}

}  // namespace

SimulatedPeopleScene::SimulatedPeopleScene(PeopleSceneParams params) : params_(std::move(params)) {
  std::mt19937_64 rng(params_.seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < params_.chairs; ++i) add_furniture(furniture_, rng, 0.42, 0.42, 0.015);
  for (int i = 0; i < params_.tables; ++i) add_furniture(furniture_, rng, 1.2, 0.7, 0.03);

  std::vector<Walker> walkers;
  // The crossers walk diagonals that cross in front of the scanner, 0.4 m apart where they meet.
  const std::vector<std::vector<Eigen::Vector2d>> routes{{{1.5, -2.5}, {5.0, 2.5}}, {{1.9, 2.5}, {5.4, -2.5}}};
  for (const auto& route : routes) {
    Walker w;
    w.route = route;
    w.position = route[0];
    w.next = 1;
    w.target = route[1];
    w.speed = 0.9 + 0.3 * u(rng);
    walkers.push_back(w);
  }
  for (int i = 0; i < params_.walkers; ++i) {
    Walker w;
    w.position = random_point(rng);
    w.target = random_point(rng);
    w.speed = 0.6 + 0.8 * u(rng);
    walkers.push_back(w);
  }
  for (auto& w : walkers) {
    w.leg_radius = 0.05 + 0.025 * u(rng);
    w.phase = 2.0 * std::numbers::pi * u(rng);
    const Eigen::Vector2d to = w.target - w.position;
    w.heading = to / std::max(to.norm(), 1e-9);
  }
  people_ = static_cast<int>(walkers.size());

  const double period = 1.0 / params_.laser.rate_hz;
  const int n = static_cast<int>(params_.duration_s * params_.laser.rate_hz);
  double t = 0.0;
  for (int k = 0; k < n; ++k) {
    for (; t < k * period; t += kSimStep)
      for (auto& w : walkers) step(w, rng);
    std::vector<Circle> legs;
    for (int p = 0; p < people_; ++p)
      for (const auto& c : legs_of(walkers[static_cast<std::size_t>(p)], p)) legs.push_back(c);
    frames_.push_back(std::move(legs));
  }
}

std::optional<double> range_to(const std::vector<Cylinder>& cylinders, double bearing_rad) {
  const Eigen::Vector2d dir{std::cos(bearing_rad), std::sin(bearing_rad)};
  std::optional<double> range;
  for (const auto& c : cylinders)
    if (const auto t = hit(dir, c); t && (!range || *t < *range)) range = *t;
  return range;
}

PlanarScan render_cylinders(const SimulatedLaser& laser, const std::vector<Cylinder>& cylinders, double t_s) {
  PlanarScan scan = empty_scan(laser, t_s);
  for (std::size_t i = 0; i < beams_of(laser); ++i) {
    const auto range = range_to(cylinders, scan.bearing_rad(i));
    scan.ranges_m.push_back(range && *range <= laser.max_range_m ? std::optional<float>(static_cast<float>(*range))
                                                                 : std::nullopt);
  }
  return scan;
}

SimulatedScan SimulatedPeopleScene::scan(int k) const {
  const auto& laser = params_.laser;
  SimulatedScan out;
  out.scan = empty_scan(laser, k / laser.rate_hz);
  const std::size_t beams = beams_of(laser);
  std::mt19937_64 rng(params_.seed * 1000003ULL + static_cast<std::uint64_t>(k));
  std::normal_distribution<double> noise(0.0, laser.range_sd_m);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const auto& legs = frames_[static_cast<std::size_t>(k)];
  std::vector<int> echoes(static_cast<std::size_t>(people_), 0);
  for (std::size_t i = 0; i < beams; ++i) {
    const double a = out.scan.bearing_rad(i);
    const Eigen::Vector2d dir{std::cos(a), std::sin(a)};
    double range = hit_room(dir);
    int person = -1;
    for (const auto* set : {&furniture_, &legs})
      for (const auto& c : *set)
        if (const auto t = hit(dir, c.shape); t && *t < range) {
          range = *t;
          person = c.person;
        }
    range += noise(rng);
    if (range > laser.max_range_m || u(rng) < params_.dropout) {
      out.scan.ranges_m.push_back(std::nullopt);
      continue;
    }
    out.scan.ranges_m.push_back(static_cast<float>(range));
    if (person >= 0) ++echoes[static_cast<std::size_t>(person)];
  }
  for (int p = 0; p < people_; ++p) {
    if (echoes[static_cast<std::size_t>(p)] < 3) continue;
    const auto& a = legs[2 * static_cast<std::size_t>(p)], &b = legs[2 * static_cast<std::size_t>(p) + 1];
    out.people.push_back({p, 0.5 * (a.shape.centre + b.shape.centre)});
  }
  return out;
}

}  // namespace minder::core::people
