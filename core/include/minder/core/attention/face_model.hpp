// The generic 3-D face used by the head pose solver and by the rendered evaluation scenes, and the
// 68-point iBUG landmark layout (dlib's shape predictor and the 300-W .pts files use it).
//
// Model frame: millimetres, origin inside the head behind the nose bridge, x toward the image's
// right and y down when the face looks straight into the camera, z away from the camera (the
// nose tip has the smallest z). Point i of the model is iBUG landmark i (0-based). Immutable; thread-safe.
#pragma once

#include <opencv2/core.hpp>

#include <array>

namespace minder::core::attention {

inline constexpr int kLandmarkCount = 68;
using Landmarks = std::array<cv::Point2f, kLandmarkCount>;

// 0-based iBUG indices. "left"/"right" are the image's sides for a frontal face.
inline constexpr int kNoseTip = 30;
inline constexpr int kLeftEyeFirst = 36;   // 36..41, the eye on the image's left
inline constexpr int kRightEyeFirst = 42;  // 42..47
inline constexpr int kLeftEyeOuter = 36;
inline constexpr int kRightEyeOuter = 45;

[[nodiscard]] const std::array<cv::Point3f, kLandmarkCount>& face_model();

// Centre of the six points of the eye starting at `first` (kLeftEyeFirst or kRightEyeFirst).
[[nodiscard]] cv::Point2f eye_centre(const Landmarks& points, int first);

// Distance between the outer eye corners (36, 45): the 300-W "inter-ocular" normaliser.
[[nodiscard]] double inter_ocular(const Landmarks& points);

}  // namespace minder::core::attention
