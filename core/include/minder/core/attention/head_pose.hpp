// Continuous head pose from 68 landmarks: cv::solvePnP against the generic face (face_model.hpp).
// Pure functions over values; thread-safe.
//
// Angles are degrees in the camera frame (x right, y down, z forward):
//   yaw > 0   the face turned toward the image's right,
//   pitch > 0 the face tilted up,
//   roll > 0  the face rotated clockwise in the image.
// The head rotation is R = Ry(-yaw) * Rx(-pitch) * Rz(roll) applied to the model, so the face's
// outward direction R * (0, 0, -1) = (sin yaw cos pitch, -sin pitch, -cos yaw cos pitch).
#pragma once

#include <minder/core/attention/face_model.hpp>
#include <minder/core/types.hpp>

#include <optional>

namespace minder::core::attention {

// Pinhole intrinsics in pixels. Without configured values, default_intrinsics() is used.
struct CameraIntrinsics {
  double fx = 0.0;
  double fy = 0.0;
  double cx = 0.0;
  double cy = 0.0;

  bool operator==(const CameraIntrinsics&) const = default;
};

// The documented default for an uncalibrated camera: focal length = image width in pixels
// (a horizontal field of view of about 53 degrees), principal point at the image centre.
[[nodiscard]] CameraIntrinsics default_intrinsics(cv::Size image);

struct PoseAngles {
  double yaw_deg = 0.0;
  double pitch_deg = 0.0;
  double roll_deg = 0.0;
};

struct HeadPose {
  PoseAngles angles;
  cv::Vec3d position_mm;  // the model origin in camera coordinates
  double reprojection_rms_px = 0.0;
  double confidence = 0.0;  // 1 - rms / (kConfidenceScale * inter-ocular), clamped to [0, 1]
};

inline constexpr double kConfidenceScale = 0.15;

// Pose of the face whose landmarks are `points`; empty when solvePnP fails or the result is
// behind the camera.
[[nodiscard]] std::optional<HeadPose> estimate_head_pose(const Landmarks& points, const CameraIntrinsics& k);

[[nodiscard]] cv::Matx33d rotation_from_angles(const PoseAngles& a);
[[nodiscard]] PoseAngles angles_from_rotation(const cv::Matx33d& r);

// The generic face (optionally with per-point model offsets `model`) at pose `a` and position
// `position_mm`, projected through `k`. Used to render known-answer scenes and in tests.
[[nodiscard]] Landmarks project_face(const PoseAngles& a, const cv::Vec3d& position_mm, const CameraIntrinsics& k);
[[nodiscard]] Landmarks project_face(const std::array<cv::Point3f, kLandmarkCount>& model, const PoseAngles& a,
                                     const cv::Vec3d& position_mm, const CameraIntrinsics& k);

// Yaw within ±front_half_width_deg is front; beyond it left (negative) or right (positive).
struct PoseClassBounds {
  double front_half_width_deg = 15.0;

  bool operator==(const PoseClassBounds&) const = default;
};

[[nodiscard]] PoseClass classify_yaw(double yaw_deg, const PoseClassBounds& bounds = {});
[[nodiscard]] const char* to_string(PoseClass c);

}  // namespace minder::core::attention
