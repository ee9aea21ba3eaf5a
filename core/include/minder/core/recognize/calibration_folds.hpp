// The cross-validation folds of threshold calibration (recognizer.hpp) and what they measure.
//
// plan_folds deals the samples of every class into min(largest class, max_folds) folds by their
// position within the class (the j-th sample of a class goes to fold j mod folds); a class with
// a single sample is never held out, so every class keeps at least one training sample in
// every fold. Each fold model is trained on the samples the fold does not hold out; each
// held-out sample gives its distance to its own class (genuine) and to the nearest other class
// (stranger), both in that fold model's Classifier::distance_scale() units.
//
// held_out_by_retraining trains one model per fold (any method). DCV derives the same numbers
// from the full set's Gram matrix without retraining (dcv.hpp, train_dcv). Pure functions:
// thread-safe.
#pragma once

#include <minder/core/recognize/classifier.hpp>

#include <cstddef>
#include <optional>
#include <vector>

namespace minder::core::recognize {

struct FoldPlan {
  std::size_t folds = 0;
  std::vector<std::optional<std::size_t>> holding_out;  // per face: the fold holding it out, if any
};

[[nodiscard]] FoldPlan plan_folds(const std::vector<LabelledFace>& faces, int max_folds);

struct HeldOutDistance {
  int label = 0;                           // the held-out sample's class
  double genuine = 0.0;                    // to its own class
  std::optional<ClassDistance> stranger;   // the nearest other class (none with one class left)
};

// One entry per held-out sample, fold by fold.
[[nodiscard]] std::vector<HeldOutDistance> held_out_by_retraining(const RecognizerParams& params,
                                                                  const std::vector<LabelledFace>& faces,
                                                                  const FoldPlan& plan);

}  // namespace minder::core::recognize
