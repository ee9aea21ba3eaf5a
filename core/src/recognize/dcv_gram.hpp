// DCV's null-space projection in the small-sample regime (d > N), through one Gram matrix.
//
// Per class c pick a reference sample r_c; the within-class differences d_i = x_i − x_{r_c}
// (one per non-reference sample, n = N − C of them) span the range of S_W. With G = DᵀD (n×n,
// Cholesky-factored once) the projection onto that range is P = D G⁻¹ Dᵀ, and every sample of
// class c has the same common vector x_com^c = (I − P) x_{r_c}.
//
// Calibration folds (calibration_folds.hpp) hold some samples out. A fold model's within-class
// span is a subspace of the full one, and the difference of the two projections is the
// projection onto span(D G⁻¹ K) for a small K (one column per held-out sample: a unit vector
// for a held-out difference, and for a class whose reference is held out the indicator of its
// remaining samples), so with S = Kᵀ G⁻¹ K
//     uᵀ (I − P_fold) v = uᵀ (I − P) v + (Kᵀ G⁻¹ Dᵀ u)ᵀ S⁻¹ (Kᵀ G⁻¹ Dᵀ v).
// That gives every fold's common-vector Gram and held-out projections without retraining. The
// coordinates are ordered fold by fold, so the blocks of G⁻¹ a fold needs come from one
// trailing triangular solve.
// Cost: the Gram (N²d/2), one Cholesky (n³/6) and the fold blocks (≈ n³/6) instead of
// 1 + folds full trainings. Immutable once built: thread-safe.
#pragma once

#include <minder/core/recognize/calibration_folds.hpp>

#include <Eigen/Dense>

#include <optional>
#include <vector>

namespace minder::core::recognize {

class DcvGram {
 public:
  // x: d×N features, one column per sample; cls[i] in [0, classes) its class (every class
  // present); plan, if given, orders the coordinates for held_out(). Empty when the
  // differences are numerically dependent (duplicate samples) or there are none.
  [[nodiscard]] static std::optional<DcvGram> build(const Eigen::MatrixXf& x, const std::vector<int>& cls,
                                                    int classes, const FoldPlan* plan);

  // x_com^c, one column per class (d×C).
  [[nodiscard]] Eigen::MatrixXd common_vectors() const;

  // The held-out distances of the plan given to build(), in each fold model's units
  // (DcvClassifier::distance_scale()). `labels` maps a class index to its label; eigenvalues
  // below null_tolerance x the largest are dropped as in training. Empty when a fold's common
  // vectors coincide (the fold model could not be trained either): returns false then.
  [[nodiscard]] bool held_out(const std::vector<int>& labels, double null_tolerance,
                              std::vector<HeldOutDistance>& out) const;

 private:
  DcvGram() = default;

  std::vector<int> cls_;
  int classes_ = 0;
  std::optional<FoldPlan> plan_;
  std::vector<int> ref_;          // per class: its reference sample
  std::vector<int> coord_;        // per sample: its difference's coordinate, -1 for a reference
  std::vector<int> sample_;       // per coordinate: the sample
  Eigen::MatrixXf d_;             // d×n differences
  Eigen::MatrixXd xref_;          // d×C reference samples
  Eigen::MatrixXd l_;             // Cholesky factor of G (lower)
  Eigen::MatrixXd zref_;          // G⁻¹ Dᵀ x_ref, n×C
  Eigen::MatrixXd common_gram_;   // x_ref_cᵀ (I − P) x_ref_c', C×C
};

}  // namespace minder::core::recognize
