// Visual focus of attention: which target a head points at (Afroze & Hoque's VFOA = f(H, O)).
// Pure functions over values; thread-safe.
//
// Geometry is a plan view in metres, camera frame: x toward the image's right, z forward from
// the robot's camera (the robot is the origin). The head line starts at the nose tip and runs
// along the yaw, d = (sin yaw, -cos yaw); an object at azimuth a and range r sits at
// (r sin a, r cos a). The angle between the head line and the line from the nose tip to an
// object is Afroze & Hoque's tan θ = |(m1 - m2) / (1 + m1 m2)| with m = dz/dx; a vertical line
// has no slope and is handled exactly (see line_angle_deg). Objects behind the head are never targets.
#pragma once

#include <minder/core/attention/object_registry.hpp>
#include <minder/core/types.hpp>

#include <optional>
#include <string>
#include <vector>

namespace minder::core::attention {

inline constexpr const char* kRobotId = "robot";

struct VfoaParams {
  double max_angle_deg = 15.0;   // beyond an object's edge, as seen from the head
  double default_range_m = 1.0;  // for objects registered without a range, and detected ones
  bool robot_target = true;      // report the robot when the person faces the camera
  double robot_angle_deg = 10.0;

  bool operator==(const VfoaParams&) const = default;
};

// Slope dz/dx of a direction; empty for a vertical line (dx == 0).
[[nodiscard]] std::optional<double> slope(const cv::Point2d& direction);

// Acute angle in degrees, [0, 90], between two lines given by their slopes (empty = vertical).
[[nodiscard]] double line_angle_deg(std::optional<double> m1, std::optional<double> m2);

struct GazeRay {
  cv::Point2d origin_m;  // nose tip
  double yaw_deg = 0.0;
};

struct TargetCandidate {
  std::string id;
  std::string name;
  cv::Point2d position_m;
  double half_width_m = 0.0;
};

// Plan positions of the objects that have a direction (azimuth), in list order.
[[nodiscard]] std::vector<TargetCandidate> target_candidates(const std::vector<SceneObject>& objects,
                                                             const VfoaParams& params);

// The target the ray points at: the object with the smallest angle beyond its edge if that is
// within max_angle_deg, unless the robot is nearer in angle and within robot_angle_deg; empty
// when neither. `angle_deg` in the answer is the angle to the target's centre line.
[[nodiscard]] std::optional<AttentionTarget> map_target(const GazeRay& ray, const std::vector<TargetCandidate>& candidates,
                                                        const VfoaParams& params);

// Afroze & Hoque's three-object rule: left pose -> left object (0), front -> middle (1),
// right -> right (2).
[[nodiscard]] int three_object_index(PoseClass pose);

}  // namespace minder::core::attention
