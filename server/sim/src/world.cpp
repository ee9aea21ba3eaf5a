#include <minder/server/sim/world.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace minder::server::sim {
namespace {

constexpr double kRad = std::numbers::pi / 180.0;

// Ray (ox, oy) + s·(dx, dy) against an axis-aligned box (slab method); nearest s ≥ 0.
std::optional<double> ray_box(double ox, double oy, double dx, double dy, const Box& b) {
  double lo = 0.0, hi = 1e9;
  const double o[2] = {ox, oy}, d[2] = {dx, dy}, mn[2] = {b.x0, b.y0}, mx[2] = {b.x1, b.y1};
  for (int i = 0; i < 2; ++i) {
    if (std::abs(d[i]) < 1e-12) {
      if (o[i] < mn[i] || o[i] > mx[i]) return std::nullopt;
      continue;
    }
    double a = (mn[i] - o[i]) / d[i], c = (mx[i] - o[i]) / d[i];
    if (a > c) std::swap(a, c);
    lo = std::max(lo, a), hi = std::min(hi, c);
    if (lo > hi) return std::nullopt;
  }
  return lo;
}

std::optional<double> ray_circle(double ox, double oy, double dx, double dy, double cx, double cy, double r) {
  const double fx = ox - cx, fy = oy - cy;
  const double b = fx * dx + fy * dy, c = fx * fx + fy * fy - r * r;
  const double disc = b * b - c;
  if (disc < 0) return std::nullopt;
  const double s = -b - std::sqrt(disc);
  if (s >= 0) return s;
  return c < 0 ? std::optional(0.0) : std::nullopt;
}

}  // namespace

std::array<LegCircle, 2> legs_of(const Person& p) {
  const double a = p.walk_deg * kRad, fx = std::cos(a), fy = std::sin(a);  // forward; left is (-fy, fx)
  const double along = kLegSwingM * p.swing * std::sin(p.gait_phase), across = kLegSpreadM / 2.0;
  return {LegCircle{p.x + along * fx - across * fy, p.y + along * fy + across * fx, kLegRadiusM},
          LegCircle{p.x - along * fx + across * fy, p.y - along * fy - across * fx, kLegRadiusM}};
}

World::World(WorldParams p, Pose robot, std::vector<Person> people)
    : params_(std::move(p)), robot_(robot), people_(std::move(people)) {}

// The legs swing in proportion to the distance walked; standing, they come together within
// about a quarter of a second.
void World::stride(Person& p, double walked_m, double dt) const {
  constexpr double kSettleS = 0.25;
  p.gait_phase = std::fmod(p.gait_phase + 2.0 * std::numbers::pi * walked_m / kStrideM, 2.0 * std::numbers::pi);
  p.swing = walked_m > 0.0 ? 1.0 : std::max(0.0, p.swing - dt / kSettleS);
}

void World::walk(Person& p, double dt) {
  const double x0 = p.x, y0 = p.y;
  walk_path(p, dt);
  stride(p, std::hypot(p.x - x0, p.y - y0), dt);
}

void World::walk_path(Person& p, double dt) {
  if (p.loop && p.next >= p.path.size()) p.next = 0;
  if (!present(p)) return;
  const double s = p.speed_mps * dt;
  if (p.next >= p.path.size() || t_ < p.paused_until) {
    // Standing: the robot came too close, so they step back, away from its body.
    if (robot_gap(p, p.x, p.y) < params_.personal_space_m) {
      const double h = params_.robot_half_m;
      const double ax = std::clamp(p.x, robot_.x - h, robot_.x + h), ay = std::clamp(p.y, robot_.y - h, robot_.y + h);
      const bool inside = ax == p.x && ay == p.y;
      const double away = inside ? std::atan2(p.y - robot_.y, p.x - robot_.x) : std::atan2(p.y - ay, p.x - ax);
      step_clear(p, away / kRad, s, false);
    }
    return;
  }
  const Waypoint& w = p.path[p.next];
  const double dx = w.x - p.x, dy = w.y - p.y, d = std::hypot(dx, dy);
  const bool spot_taken = in_the_way(p, w.x, w.y, true).has_value();
  if (d <= s && !spot_taken) {
    p.x = w.x, p.y = w.y;
    p.paused_until = t_ + w.pause_s;
    ++p.next;
    return;
  }
  const double step = std::min(s, d);
  if (spot_taken && in_the_way(p, p.x + dx / d * step, p.y + dy / d * step, false)) {
    // The robot or someone stands where they were going, and they are as close as they will come:
    // they stop here instead.
    p.paused_until = t_ + w.pause_s;
    ++p.next;
    return;
  }
  if (step_clear(p, std::atan2(dy, dx) / kRad, step, true)) p.facing_deg = p.walk_deg;
}

// One step of step_m toward `toward_deg`, or, when that would bring the walker too close to the
// robot or someone else (in_the_way), the nearest direction turned away from what is in the way
// (15° at a time, up to turning back) that does not, inside the room and clear of the furniture
// (`on_path`: `toward_deg` is along the walker's own path, walkable as given). False when there is
// none: they wait.
bool World::step_clear(Person& p, double toward_deg, double step_m, bool on_path) {
  constexpr double kTurnDeg = 15.0;
  constexpr int kTurns = 12;
  const auto at = [&](double a) {
    return std::pair{p.x + step_m * std::cos(a * kRad), p.y + step_m * std::sin(a * kRad)};
  };
  const auto [fx, fy] = at(toward_deg);
  const auto blocker = in_the_way(p, fx, fy, false);
  if (!blocker && (on_path || walkable(p, fx, fy))) {
    p.x = fx, p.y = fy, p.walk_deg = toward_deg;
    return true;
  }
  double side = 1.0;  // what is in the way on the left: turn right
  if (blocker) side = std::remainder(std::atan2(blocker->second - p.y, blocker->first - p.x) / kRad - toward_deg, 360.0) > 0.0 ? -1.0 : 1.0;
  for (int k = 1; k <= kTurns; ++k) {
    const double a = toward_deg + side * kTurnDeg * k;
    const auto [nx, ny] = at(a);
    if (in_the_way(p, nx, ny, false) || !walkable(p, nx, ny)) continue;
    p.x = nx, p.y = ny, p.walk_deg = a;
    return true;
  }
  return false;
}

// Where the walker keeps its distance: the robot's body by personal_space_m, everyone else's by
// passing_m. The centre of the first one (x, y) is too close to — `absolute` — or, else, that a
// step from where the walker is to (x, y) brings closer while too close; nullopt when none.
std::optional<std::pair<double, double>> World::in_the_way(const Person& p, double x, double y, bool absolute) const {
  const auto too_close = [&](double before, double after, double need) {
    return after < need && (absolute || after < before);
  };
  if (too_close(robot_gap(p, p.x, p.y), robot_gap(p, x, y), params_.personal_space_m)) return std::pair{robot_.x, robot_.y};
  for (const auto& o : people_) {
    if (&o == &p || !present(o)) continue;
    const auto gap = [&](double ax, double ay) { return std::hypot(ax - o.x, ay - o.y) - o.radius_m - p.radius_m; };
    if (too_close(gap(p.x, p.y), gap(x, y), params_.passing_m)) return std::pair{o.x, o.y};
  }
  return std::nullopt;
}

double World::robot_gap(const Person& p, double x, double y) const {
  const double h = params_.robot_half_m;
  return std::hypot(x - std::clamp(x, robot_.x - h, robot_.x + h), y - std::clamp(y, robot_.y - h, robot_.y + h)) -
         p.radius_m;
}

bool World::walkable(const Person& p, double x, double y) const {
  const double r = p.radius_m;
  if (x < r || x > params_.depth_m - r || std::abs(y) > params_.width_m / 2 - r) return false;
  return std::none_of(params_.furniture.begin(), params_.furniture.end(), [&](const Box& b) {
    return x > b.x0 - r && x < b.x1 + r && y > b.y0 - r && y < b.y1 + r;
  });
}

void World::step(double dt, double left, double right) {
  t_ += dt;
  for (auto& p : people_) walk(p, dt);
  // People face the robot when standing (they are being followed, and look back at it), unless
  // they stopped looking at it.
  for (auto& p : people_)
    if (p.watches_robot || ((p.next >= p.path.size() || t_ < p.paused_until) && t_ < p.faces_robot_until_s))
      p.facing_deg = std::atan2(robot_.y - p.y, robot_.x - p.x) / kRad;
  const double vl = left * params_.full_scale_mps, vr = right * params_.full_scale_mps;
  const double v = (vl + vr) / 2.0, w = (vr - vl) / params_.wheel_base_m;  // rad/s, CCW
  const Pose before = robot_;
  robot_.heading_deg += w * dt / kRad;
  robot_.x += v * dt * std::cos(robot_.heading_deg * kRad);
  robot_.y += v * dt * std::sin(robot_.heading_deg * kRad);
  const bool touching = in_contact();
  if (touching && !touching_) ++collisions_;
  if (touching) robot_ = before;  // a bump stops the robot where it was
  touching_ = touching;
}

bool World::in_contact() const {
  const double h = params_.robot_half_m;
  const Box me{robot_.x - h, robot_.y - h, robot_.x + h, robot_.y + h};
  if (me.x0 < 0 || me.x1 > params_.depth_m || me.y0 < -params_.width_m / 2 || me.y1 > params_.width_m / 2) return true;
  for (const auto& b : params_.furniture)
    if (me.x0 < b.x1 && me.x1 > b.x0 && me.y0 < b.y1 && me.y1 > b.y0) return true;
  for (const auto& p : people_) {
    if (!present(p)) continue;
    const double cx = std::clamp(p.x, me.x0, me.x1), cy = std::clamp(p.y, me.y0, me.y1);
    if (std::hypot(p.x - cx, p.y - cy) < p.radius_m) return true;
  }
  return false;
}

std::optional<double> World::range(double bearing_deg, double max_m, Sees sees) const {
  const double a = (robot_.heading_deg + bearing_deg) * kRad, dx = std::cos(a), dy = std::sin(a);
  const double ox = robot_.x, oy = robot_.y;
  double best = max_m + 1.0;
  const Box room{0.0, -params_.width_m / 2, params_.depth_m, params_.width_m / 2};
  // Inside the room the far wall is the exit point of the ray.
  for (const double s : {(dx > 0 ? room.x1 - ox : room.x0 - ox) / dx, (dy > 0 ? room.y1 - oy : room.y0 - oy) / dy})
    if (std::isfinite(s) && s >= 0) best = std::min(best, s);
  for (const auto& b : params_.furniture)
    if (const auto s = ray_box(ox, oy, dx, dy, b)) best = std::min(best, *s);
  const auto hit = [&](double cx, double cy, double r) {
    if (const auto s = ray_circle(ox, oy, dx, dy, cx, cy, r)) best = std::min(best, *s);
  };
  for (const auto& p : people_) {
    if (!present(p)) continue;
    if (sees == Sees::bodies) hit(p.x, p.y, p.radius_m);
    else
      for (const auto& leg : legs_of(p)) hit(leg.x, leg.y, leg.radius);
  }
  best -= params_.robot_half_m;  // the laser and the sonars sit on the robot's front edge
  if (best > max_m) return std::nullopt;
  return std::max(0.0, best);
}

double World::distance_to(const Person& p) const {
  return std::max(0.0, std::hypot(p.x - robot_.x, p.y - robot_.y) - p.radius_m - params_.robot_half_m);
}

double World::bearing_to(const Person& p) const {
  double b = std::atan2(p.y - robot_.y, p.x - robot_.x) / kRad - robot_.heading_deg;
  while (b > 180.0) b -= 360.0;
  while (b <= -180.0) b += 360.0;
  return b;
}

}  // namespace minder::server::sim
