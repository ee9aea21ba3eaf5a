// The open-set recognition model: a trained Classifier plus a distance threshold T_c per
// class (Fahn & Wang, Eq. 20). A probe whose nearest class is farther than that class's threshold
// is NULL: a stranger.
//
// Thresholds come from the enrolment samples only, never from probes (calibrate_thresholds):
// the samples of every class are dealt into up to ThresholdParams::max_folds folds; each fold
// is held out in turn and the classifier trained on the rest (calibration_folds.hpp; DCV
// derives every fold model from the full set's Gram matrix instead). A held-out sample of class c
// gives a genuine distance (to c) and a stranger distance (to the nearest class other than c,
// i.e. what it would score were c not enrolled). Each T_c balances the two error rates over
// the pooled samples, shrunk toward the class's own samples by ThresholdParams::class_weight.
// Classes with a single sample take the pooled threshold.
//
// Background cohort: faces of people nobody enrolled (a generic cohort, strangers the robot
// has seen), grouped by person. They are trained as extra classes, so one enrolled person is
// enough, and a probe nearer to a background face than to every enrolled person is a stranger.
// Calibration then holds out background people too (fold by fold, each person wholly in one
// fold): a held-out background face nearest to an enrolled class is an impostor score against
// it, one nearest to another background person a stranger refused at any threshold. The pooled
// threshold balances genuine and impostor scores (stranger_cost) and never accepts more than
// ThresholdParams::max_stranger_accept of the impostors, so the stranger floor comes from
// people who are not enrolled instead of from the enrolled classes' spread, and adding people
// to the gallery adds candidates without loosening anyone's threshold.
//
// Thread-safety: a Recognizer is immutable once built; predict() may be called concurrently.
// Share it as std::shared_ptr<const Recognizer> (see model_holder.hpp).
#pragma once

#include <minder/core/recognize/calibration_folds.hpp>
#include <minder/core/recognize/classifier.hpp>

#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <string_view>

namespace minder::core::recognize {

// Why a probe was named or refused, in the model's distance unit.
struct Match {
  std::optional<int> label;  // the nearest class when within its threshold; empty = stranger
  int nearest = 0;           // the nearest enrolled class, whatever the threshold
  double distance = 0.0;     // to the nearest enrolled class
  double threshold = 0.0;    // T_nearest
  std::optional<double> next_distance;        // to the second-nearest enrolled class, if any
  std::optional<double> background_distance;  // to the nearest background person, if any
  [[nodiscard]] double score() const { return threshold > 0 ? distance / threshold : distance; }
  // A background person is at least as near as every enrolled one: refused at any threshold.
  [[nodiscard]] bool nearer_background() const { return background_distance && *background_distance <= distance; }
};

class Recognizer {
 public:
  // Trains params.method on `faces` (normalised crops) and calibrates the thresholds; this is
  // the whole retraining step. Throws std::invalid_argument on unusable input.
  // `background` holds normalised crops of people nobody enrolled, labelled by person (labels
  // only group them; they need not differ from enrolled labels). Without a background, at least
  // two enrolled classes are needed; with one, at least one.
  [[nodiscard]] static std::shared_ptr<const Recognizer> train(
      const RecognizerParams& params, const std::vector<LabelledFace>& faces,
      const std::vector<LabelledFace>& background = {});
  // Restores a model written by serialize(). Throws std::runtime_error when malformed.
  [[nodiscard]] static std::shared_ptr<const Recognizer> deserialize(std::string_view blob);

  // `background`: the classifier's labels that are background people, not enrolled ones.
  Recognizer(Method method, NormalizeParams normalize, std::unique_ptr<const Classifier> classifier,
             std::map<int, double> thresholds, std::set<int> background = {});

  // `face` is a crop made with normalize() (normalize_face with these params).
  [[nodiscard]] Match predict(const cv::Mat& face) const;
  [[nodiscard]] std::string serialize() const;

  [[nodiscard]] Method method() const { return method_; }
  [[nodiscard]] const NormalizeParams& normalize() const { return normalize_; }
  [[nodiscard]] const std::map<int, double>& thresholds() const { return thresholds_; }
  [[nodiscard]] const Classifier& classifier() const { return *classifier_; }
  [[nodiscard]] const std::set<int>& background() const { return background_; }

 private:
  Method method_;
  NormalizeParams normalize_;
  std::unique_ptr<const Classifier> classifier_;
  std::map<int, double> thresholds_;
  std::set<int> background_;
};

// The calibration described above, on its own; label -> T_c for every class in `faces`.
// Fold distances are measured in each fold model's Classifier::distance_scale() and the
// thresholds returned in `unit`, the distance_scale() of the model they will serve.
[[nodiscard]] std::map<int, double> calibrate_thresholds(const RecognizerParams& params,
                                                         const std::vector<LabelledFace>& faces,
                                                         double unit);

// The thresholds from held-out distances already measured (for every class in `faces`).
[[nodiscard]] std::map<int, double> thresholds_from(const RecognizerParams& params,
                                                    const std::vector<LabelledFace>& faces,
                                                    const std::vector<HeldOutDistance>& held_out, double unit);

// The held-out distances of `plan`: derived by DCV where it can (train_dcv), else retrained.
[[nodiscard]] std::vector<HeldOutDistance> held_out_distances(const RecognizerParams& params,
                                                              const std::vector<LabelledFace>& faces,
                                                              const FoldPlan& plan);

// The calibration with a background cohort described above: label -> T_c for every enrolled
// class, in `unit`. `background` is labelled with the classifier's background labels.
[[nodiscard]] std::map<int, double> thresholds_with_background(const RecognizerParams& params,
                                                               const std::vector<LabelledFace>& faces,
                                                               const std::vector<LabelledFace>& background,
                                                               double unit);

// The largest threshold accepting at most `max_accept` of `impostor` (values may be infinite:
// refused at any threshold); infinity when even the largest finite one stays within it.
[[nodiscard]] double impostor_cap(std::vector<double> impostor, double max_accept);

// The threshold between genuine and stranger distances minimising
// rejected-genuine-rate + stranger_cost x accepted-stranger-rate (midway across ties).
// Either set may be empty, not both.
[[nodiscard]] double balanced_threshold(std::vector<double> genuine, std::vector<double> stranger,
                                        double stranger_cost);

}  // namespace minder::core::recognize
