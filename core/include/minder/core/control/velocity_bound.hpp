// The multimodal paper's Eq. 16: the fastest a target can move across the optical axis and still
// appear in two consecutive processed frames, V = D_o·W_i / (D_i·ΔT). Pure.
#pragma once

namespace minder::core::control {

struct VelocityBoundParams {
  double image_width_m = 4.8e-3;   // W_i, width of the image plane (the paper: 4.8 mm)
  double image_distance_m = 0.03;  // D_i, image plane to rear principal plane (the paper: ≈ 3 cm)

  bool operator==(const VelocityBoundParams&) const = default;
};

// `object_distance_m` = D_o, `frame_interval_s` = ΔT (> 0). The paper's case: 0.5 m, 1/20 s → 1.6 m/s.
[[nodiscard]] double velocity_bound_mps(double object_distance_m, double frame_interval_s,
                                        const VelocityBoundParams& p = {});

}  // namespace minder::core::control
