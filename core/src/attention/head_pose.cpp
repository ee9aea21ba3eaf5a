#include <minder/core/attention/head_pose.hpp>

#include <opencv2/calib3d.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace minder::core::attention {
namespace {

constexpr double kDegPerRad = 180.0 / CV_PI;

cv::Matx33d camera_matrix(const CameraIntrinsics& k) {
  return {k.fx, 0.0, k.cx, 0.0, k.fy, k.cy, 0.0, 0.0, 1.0};
}

cv::Matx33d rot_x(double a) {
  const double c = std::cos(a), s = std::sin(a);
  return {1, 0, 0, 0, c, -s, 0, s, c};
}
cv::Matx33d rot_y(double a) {
  const double c = std::cos(a), s = std::sin(a);
  return {c, 0, s, 0, 1, 0, -s, 0, c};
}
cv::Matx33d rot_z(double a) {
  const double c = std::cos(a), s = std::sin(a);
  return {c, -s, 0, s, c, 0, 0, 0, 1};
}

}  // namespace

CameraIntrinsics default_intrinsics(cv::Size image) {
  const double f = image.width;
  return {f, f, image.width / 2.0, image.height / 2.0};
}

cv::Matx33d rotation_from_angles(const PoseAngles& a) {
  return rot_y(-a.yaw_deg / kDegPerRad) * rot_x(-a.pitch_deg / kDegPerRad) * rot_z(a.roll_deg / kDegPerRad);
}

PoseAngles angles_from_rotation(const cv::Matx33d& r) {
  // Yaw and pitch come from the face's outward direction f = R (0, 0, -1); roll is what remains
  // once they are undone, so the three compose back to R exactly.
  const cv::Vec3d f(-r(0, 2), -r(1, 2), -r(2, 2));
  PoseAngles a;
  a.yaw_deg = std::atan2(f[0], -f[2]) * kDegPerRad;
  a.pitch_deg = std::atan2(-f[1], std::hypot(f[0], f[2])) * kDegPerRad;
  const cv::Matx33d rest =
      rot_x(-a.pitch_deg / kDegPerRad).t() * rot_y(-a.yaw_deg / kDegPerRad).t() * r;
  a.roll_deg = std::atan2(rest(1, 0), rest(0, 0)) * kDegPerRad;
  return a;
}

Landmarks project_face(const std::array<cv::Point3f, kLandmarkCount>& model, const PoseAngles& a,
                       const cv::Vec3d& position_mm, const CameraIntrinsics& k) {
  const cv::Matx33d r = rotation_from_angles(a);
  Landmarks out;
  for (std::size_t i = 0; i < out.size(); ++i) {
    const cv::Vec3d p = r * cv::Vec3d(model[i].x, model[i].y, model[i].z) + position_mm;
    out[i] = cv::Point2f(static_cast<float>(k.fx * p[0] / p[2] + k.cx), static_cast<float>(k.fy * p[1] / p[2] + k.cy));
  }
  return out;
}

Landmarks project_face(const PoseAngles& a, const cv::Vec3d& position_mm, const CameraIntrinsics& k) {
  return project_face(face_model(), a, position_mm, k);
}

std::optional<HeadPose> estimate_head_pose(const Landmarks& points, const CameraIntrinsics& k) {
  const auto& model = face_model();
  const std::vector<cv::Point3f> object(model.begin(), model.end());
  const std::vector<cv::Point2f> image(points.begin(), points.end());
  // A frontal start at a depth consistent with the face's size makes the iterative solver
  // converge from any pose it can handle, without EPnP's flips on near-planar faces.
  const double iod = std::max(inter_ocular(points), 1.0);
  const double model_iod = cv::norm(model[kLeftEyeOuter] - model[kRightEyeOuter]);
  const double z0 = k.fx * model_iod / iod;
  const cv::Point2f c = eye_centre(points, kLeftEyeFirst) * 0.5f + eye_centre(points, kRightEyeFirst) * 0.5f;
  cv::Mat rvec = cv::Mat::zeros(3, 1, CV_64F);
  cv::Mat tvec = (cv::Mat_<double>(3, 1) << (c.x - k.cx) * z0 / k.fx, (c.y - k.cy) * z0 / k.fy, z0);
  if (!cv::solvePnP(object, image, camera_matrix(k), cv::noArray(), rvec, tvec, true, cv::SOLVEPNP_ITERATIVE))
    return std::nullopt;
  if (tvec.at<double>(2) <= 0.0) return std::nullopt;

  cv::Matx33d r;
  cv::Rodrigues(rvec, r);
  std::vector<cv::Point2f> reprojected;
  cv::projectPoints(object, rvec, tvec, camera_matrix(k), cv::noArray(), reprojected);
  double sq = 0.0;
  for (std::size_t i = 0; i < image.size(); ++i) {
    const cv::Point2f d = reprojected[i] - image[i];
    sq += d.dot(d);
  }
  HeadPose pose;
  pose.angles = angles_from_rotation(r);
  pose.position_mm = cv::Vec3d(tvec.at<double>(0), tvec.at<double>(1), tvec.at<double>(2));
  pose.reprojection_rms_px = std::sqrt(sq / static_cast<double>(image.size()));
  pose.confidence = std::clamp(1.0 - pose.reprojection_rms_px / (kConfidenceScale * iod), 0.0, 1.0);
  return pose;
}

PoseClass classify_yaw(double yaw_deg, const PoseClassBounds& bounds) {
  if (yaw_deg < -bounds.front_half_width_deg) return PoseClass::left;
  if (yaw_deg > bounds.front_half_width_deg) return PoseClass::right;
  return PoseClass::front;
}

const char* to_string(PoseClass c) {
  switch (c) {
    case PoseClass::left: return "left";
    case PoseClass::front: return "front";
    case PoseClass::right: return "right";
  }
  return "front";
}

}  // namespace minder::core::attention
