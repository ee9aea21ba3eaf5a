#include <minder/core/attention/vfoa.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace minder::core::attention {
namespace {

constexpr double kDegPerRad = 180.0 / CV_PI;
// Below this |dx| relative to the direction's length a line is treated as vertical, so slopes
// never overflow and 1 + m1 m2 never divides by a rounding residue.
constexpr double kVerticalEps = 1e-9;

}  // namespace

std::optional<double> slope(const cv::Point2d& d) {
  const double len = std::hypot(d.x, d.y);
  if (len == 0.0 || std::abs(d.x) <= kVerticalEps * len) return std::nullopt;
  return d.y / d.x;
}

double line_angle_deg(std::optional<double> m1, std::optional<double> m2) {
  if (!m1 && !m2) return 0.0;
  // One vertical line: the angle to it is 90 degrees minus the other line's inclination.
  if (!m1 || !m2) return 90.0 - std::atan(std::abs(m1 ? *m1 : *m2)) * kDegPerRad;
  const double den = 1.0 + *m1 * *m2;
  const double num = *m1 - *m2;
  if (std::abs(den) <= kVerticalEps * std::max(1.0, std::abs(num))) return 90.0;  // perpendicular
  return std::atan(std::abs(num / den)) * kDegPerRad;
}

std::vector<TargetCandidate> target_candidates(const std::vector<SceneObject>& objects, const VfoaParams& params) {
  std::vector<TargetCandidate> out;
  for (const auto& o : objects) {
    if (!o.azimuth_deg) continue;
    const double a = *o.azimuth_deg / kDegPerRad;
    const double r = o.range_m.value_or(params.default_range_m);
    out.push_back({o.id, o.name, {r * std::sin(a), r * std::cos(a)},
                   r * std::tan(o.azimuth_width_deg / 2.0 / kDegPerRad)});
  }
  return out;
}

std::optional<AttentionTarget> map_target(const GazeRay& ray, const std::vector<TargetCandidate>& candidates,
                                          const VfoaParams& params) {
  const double yaw = ray.yaw_deg / kDegPerRad;
  const cv::Point2d d(std::sin(yaw), -std::cos(yaw));
  const std::optional<double> m1 = slope(d);

  const TargetCandidate* best = nullptr;
  double best_edge = std::numeric_limits<double>::infinity();
  double best_centre = 0.0;
  for (const auto& c : candidates) {
    const cv::Point2d v = c.position_m - ray.origin_m;
    const double dist = std::hypot(v.x, v.y);
    if (dist == 0.0 || v.dot(d) <= 0.0) continue;  // the slope formula cannot tell ahead from behind
    const double centre = line_angle_deg(m1, slope(v));
    const double edge = std::max(0.0, centre - std::atan(c.half_width_m / dist) * kDegPerRad);
    if (edge < best_edge || (edge == best_edge && best && centre < best_centre)) {
      best = &c;
      best_edge = edge;
      best_centre = centre;
    }
  }

  if (params.robot_target) {
    const cv::Point2d v = -ray.origin_m;
    if (v.dot(d) > 0.0) {
      const double robot = line_angle_deg(m1, slope(v));
      if (robot <= params.robot_angle_deg && robot < best_edge) return AttentionTarget{kRobotId, "the robot", robot};
    }
  }
  if (best && best_edge <= params.max_angle_deg) return AttentionTarget{best->id, best->name, best_centre};
  return std::nullopt;
}

int three_object_index(PoseClass pose) {
  switch (pose) {
    case PoseClass::left: return 0;
    case PoseClass::front: return 1;
    case PoseClass::right: return 2;
  }
  return 1;
}

}  // namespace minder::core::attention
