// Parameters of every recognition method, with their defaults. One value struct per method,
// gathered in RecognizerParams; the server's "recognition" config section maps onto these.
#pragma once

#include <minder/core/recognize/features.hpp>
#include <minder/core/recognize/normalize.hpp>

#include <optional>
#include <string_view>

namespace minder::core::recognize {

enum class Method { dcv, eigen, fisher, lbph };
enum class FeatureKind { pixels, lbp };
// How DCV removes the within-class directions in the small-sample regime: the eigenvectors of
// AᵀA (the paper's Step 1), or Gram–Schmidt on A's columns done as a Cholesky factorisation of
// the reduced AᵀA (the paper's alternative; same common vectors, several times faster).
enum class DcvBasis { eigen, gram_schmidt };

[[nodiscard]] std::optional<Method> parse_method(std::string_view s);
[[nodiscard]] std::string_view to_string(Method m);
[[nodiscard]] std::optional<FeatureKind> parse_feature_kind(std::string_view s);
[[nodiscard]] std::string_view to_string(FeatureKind k);

// Discriminative common vectors (Fahn & Wang, section 4.1).
struct DcvParams {
  // Eigenvalues of the within-class scatter below tolerance x the largest count as zero.
  double null_tolerance = 1e-6;
  // Large-sample regime only (the exact null space of S_W has fewer than C-1 dimensions): the
  // within-class directions kept as "null space" are the smallest eigenvectors of S_W whose
  // eigenvalues together hold at most this fraction of its trace (at least C-1 of them).
  double null_energy = 0.01;
  // Scale each crop to zero mean and unit norm before DCV, so the common vectors do not
  // carry the overall brightness and contrast of the enrolment images.
  bool standardize = true;
  DcvBasis basis = DcvBasis::gram_schmidt;
  // DCV on grey levels (the paper) or on LBP histograms (features.hpp).
  FeatureKind features = FeatureKind::lbp;
  LbpFeatureParams lbp;

  bool operator==(const DcvParams&) const = default;
};

struct EigenParams {
  int components = 0;  // 0 = all

  bool operator==(const EigenParams&) const = default;
};

struct FisherParams {
  int components = 0;  // 0 = C - 1

  bool operator==(const FisherParams&) const = default;
};

struct LbphParams {
  int radius = 1;
  int neighbors = 8;
  int grid_x = 8;
  int grid_y = 8;

  bool operator==(const LbphParams&) const = default;
};

// Open-set thresholds T_c (Fahn & Wang, Eq. 20), calibrated from the enrolment samples only by
// k-fold cross-validation over each class's samples (see recognizer.hpp).
struct ThresholdParams {
  int max_folds = 5;
  // Each threshold sits between the genuine (held-out own-class) and stranger (held-out other
  // class, own class hidden) distances where the two error rates balance, weighted: a
  // stranger accepted costs `stranger_cost` times a known person rejected.
  double stranger_cost = 4.0;
  // Per-class thresholds shrink toward the pooled one; 0 = all classes share it, 1 = each
  // class on its own statistics. Per-class statistics from a handful of samples are noisy, so
  // the default is the pooled threshold.
  double class_weight = 0.0;
  // Factor on every threshold. A fold model has fewer samples per class than the final one,
  // which leaves its distances larger even in distance_scale() units, so thresholds learnt on
  // folds come out loose; < 1 tightens them.
  double margin = 0.95;
  // With a background cohort (recognizer.hpp): the threshold never lets through more than this
  // fraction of the held-out background faces, whatever the cost balance says. It is the
  // stranger-side floor, set against impostor scores rather than the enrolled classes' spread.
  double max_stranger_accept = 0.01;

  bool operator==(const ThresholdParams&) const = default;
};

struct RecognizerParams {
  Method method = Method::dcv;
  NormalizeParams normalize;
  DcvParams dcv;
  EigenParams eigen;
  FisherParams fisher;
  LbphParams lbph;
  ThresholdParams threshold;

  bool operator==(const RecognizerParams&) const = default;
};

}  // namespace minder::core::recognize
