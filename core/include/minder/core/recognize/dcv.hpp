// Discriminative common vectors (Fahn & Wang, section 4.1), exposed beyond the Classifier seam so
// tests can check its defining property: every training sample of a class projects onto the
// same Ω_c, and distinct classes onto distinct Ω_c.
//
// Training, with C classes, N samples of dimension d (classes may differ in size):
//   A = [x¹₁ − x̄¹ … x^C_M − x̄^C] (d×N); the eigenvectors of the smaller of AᵀA (N×N, when
//   d > N) and AAᵀ (d×d) with nonzero eigenvalues give Q, an orthonormal basis of the range of
//   S_W (with DcvBasis::gram_schmidt and d > N, QQᵀ is applied through a Cholesky factorisation
//   of the Gram matrix of the within-class differences instead: the same projection, no eigen
//   decomposition; see dcv_gram.hpp, which also derives every calibration fold's model from
//   that one factorisation);
//   common vectors x_com^c = x̄^c − QQᵀx̄^c (the same for every sample of the class);
//   A_com = [x_com^1 − x̄_com …]; the eigenvectors of A_comᵀA_com (C×C) give
//   W = [w₁ … w_{C−1}]; Ω_c = Wᵀx_com^c. A probe is Ω = Wᵀx, scored by Euclidean distance.
// Large-sample regime (the null space of S_W has fewer than C−1 dimensions, i.e. roughly
// d ≤ N − C): the "null space" becomes the span of the smallest eigenvectors of S_W holding at
// most DcvParams::null_energy of its trace (at least C−1 beyond the exact null space), as in Cevikalp et al. 2005;
// samples of a class then project near, not onto, Ω_c.
// Immutable once built: thread-safe.
#pragma once

#include <minder/core/recognize/calibration_folds.hpp>
#include <minder/core/recognize/classifier.hpp>


namespace minder::core::recognize {

// What DCV sees of a crop.
struct DcvFeatures {
  FeatureKind kind = FeatureKind::pixels;
  LbpFeatureParams lbp;
  bool standardize = true;
};

class DcvClassifier final : public Classifier {
 public:
  DcvClassifier(const DcvParams& params, const std::vector<LabelledFace>& faces);
  // A trained model's parts: w d x (C-1) and omegas C x (C-1), both CV_32F; labels per row.
  DcvClassifier(DcvFeatures features, cv::Size size, bool exact, cv::Mat w, cv::Mat omegas, std::vector<int> labels);
  explicit DcvClassifier(const cv::FileNode& node);

  [[nodiscard]] Method method() const override { return Method::dcv; }
  [[nodiscard]] std::vector<ClassDistance> distances(const cv::Mat& face) const override;
  void write(cv::FileStorage& fs) const override;
  // Median over classes of the distance from Ω_c to the nearest other class's Ω: the null
  // space, hence every DCV distance, shrinks as training samples are added.
  [[nodiscard]] double distance_scale() const override { return scale_; }

  [[nodiscard]] cv::Mat project(const cv::Mat& face) const;  // 1 x (C-1) CV_32F: Ω = Wᵀx
  [[nodiscard]] const cv::Mat& omegas() const { return omegas_; }  // C x (C-1), row per class
  [[nodiscard]] const std::vector<int>& labels() const { return labels_; }
  [[nodiscard]] bool exact_null_space() const { return exact_; }

 private:
  DcvFeatures features_;
  cv::Size size_;   // crop size the model expects
  bool exact_ = true;
  double scale_ = 1.0;
  cv::Mat w_;       // d x (C-1) CV_32F, orthonormal columns in the null space of S_W
  cv::Mat omegas_;  // C x (C-1) CV_32F
  std::vector<int> labels_;
};

// The model, and with a fold plan the calibration's held-out distances (calibration_folds.hpp)
// derived from the same factorisation instead of one retraining per fold. held_out_derived is
// false (and held_out empty) when that does not apply (DcvBasis::eigen, the large-sample regime, or within-class
// differences too close to dependent for the factorisation); the caller then retrains per fold.
// Throws std::invalid_argument as the constructor does.
struct DcvTraining {
  std::unique_ptr<DcvClassifier> classifier;
  bool held_out_derived = false;
  std::vector<HeldOutDistance> held_out;
};
[[nodiscard]] DcvTraining train_dcv(const DcvParams& params, const std::vector<LabelledFace>& faces,
                                    const FoldPlan* plan = nullptr);

}  // namespace minder::core::recognize
