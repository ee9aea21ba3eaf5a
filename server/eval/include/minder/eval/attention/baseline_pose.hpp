// Afroze & Hoque's left / front / right head pose classifier, kept as the baseline next to solvePnP.
// Pure functions over values; thread-safe.
//
// Two measures, both signed so that > 0 means the face is turned toward the image's right:
//  - expected pose value: 13 significant landmarks on each side of the face (kLeftSide,
//    kRightSide: five jaw points, the five brow points, the outer and inner eye corner and the
//    mouth corner). x_i is a point's horizontal distance from the nose tip divided by the
//    inter-ocular distance, p_i = 1/13 for every point, E = Σ x_i p_i per side, and the measure
//    is (E_left - E_right) / (E_left + E_right);
//  - point geometry: the distances d from each eye centre to the nose tip, as
//    (d_left - d_right) / (d_left + d_right).
// Three models (left, front, right) hold each measure's mean and spread over their training
// samples; a face is assigned to the nearest model in spread-normalised distance, both measures
// weighted equally (the combination). A model's threshold is the distance that holds 95 % of its
// own training samples.
#pragma once

#include <minder/core/attention/face_model.hpp>
#include <minder/core/attention/head_pose.hpp>

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

namespace minder::core::attention {

inline constexpr int kSideCount = 13;
inline constexpr std::array<int, kSideCount> kLeftSide{1, 2, 3, 4, 5, 17, 18, 19, 20, 21, 36, 39, 48};
inline constexpr std::array<int, kSideCount> kRightSide{15, 14, 13, 12, 11, 26, 25, 24, 23, 22, 45, 42, 54};

// E[X] = Σ x_i p_i. `p` must have the size of `x`.
[[nodiscard]] double expected_value(const std::vector<double>& x, const std::vector<double>& p);

struct BaselineFeatures {
  double expected_pose = 0.0;
  double eye_nose = 0.0;
};

[[nodiscard]] BaselineFeatures baseline_features(const Landmarks& points);

struct BaselineModel {
  BaselineFeatures mean;
  BaselineFeatures spread;  // standard deviations, floored at a small positive value
  double threshold = 0.0;
};

struct BaselineModels {
  std::array<BaselineModel, 3> models;  // indexed by PoseClass
};

struct BaselineResult {
  PoseClass pose_class = PoseClass::front;
  double distance = 0.0;
  bool within_threshold = false;
};

// Models from labelled samples; every class needs at least two samples (throws otherwise).
[[nodiscard]] BaselineModels train_baseline(const std::vector<std::pair<Landmarks, PoseClass>>& samples);

// Models trained on faces rendered from the generic face (project_face) with a fixed seed:
// yaw uniform in [-60, 60] degrees labelled by `bounds`, pitch in [-15, 15], roll in [-10, 10],
// 4 % per-axis shape scaling, 1.5 mm per-point shape noise and 1 px image noise at an
// inter-ocular distance of about 90 px. Deterministic: the same models on every run.
[[nodiscard]] BaselineModels default_baseline_models(const PoseClassBounds& bounds = {}, std::uint32_t seed = 6);

[[nodiscard]] BaselineResult classify_baseline(const BaselineFeatures& f, const BaselineModels& models);

}  // namespace minder::core::attention
