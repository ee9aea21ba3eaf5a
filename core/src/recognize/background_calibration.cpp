// Threshold calibration against a background cohort (recognizer.hpp).
#include <minder/core/recognize/recognizer.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>

namespace minder::core::recognize {

namespace {

constexpr double kRefused = std::numeric_limits<double>::infinity();

struct Scores {
  std::vector<double> genuine;
  std::vector<double> impostor;  // kRefused: nearer to a background person than to any enrolled one
};

// The distance to the nearest class in `ds` other than `own`, or kRefused when that class is a
// background person. `ds` is sorted nearest first.
double impostor_score(const std::vector<ClassDistance>& ds, std::optional<int> own, const std::set<int>& background,
                      double unit) {
  for (const auto& d : ds) {
    if (own && d.label == *own) continue;
    return background.count(d.label) ? kRefused : d.distance / unit;
  }
  return kRefused;
}

}  // namespace

double impostor_cap(std::vector<double> impostor, double max_accept) {
  if (impostor.empty()) return kRefused;
  std::sort(impostor.begin(), impostor.end());
  const auto allowed = static_cast<std::size_t>(std::floor(std::max(0.0, max_accept) * static_cast<double>(impostor.size())));
  if (allowed >= impostor.size() || !std::isfinite(impostor[allowed])) return kRefused;
  // Accepting is distance <= threshold: stop just below the first impostor beyond the allowance.
  return std::nextafter(impostor[allowed], 0.0);
}

std::map<int, double> thresholds_with_background(const RecognizerParams& params, const std::vector<LabelledFace>& faces,
                                                 const std::vector<LabelledFace>& background, double unit) {
  std::set<int> background_labels;
  for (const auto& b : background) background_labels.insert(b.label);
  const FoldPlan plan = plan_folds(faces, params.threshold.max_folds);
  // At least two folds, so every fold model keeps part of the background to train against.
  const std::size_t folds = std::max<std::size_t>(plan.folds, 2);
  std::map<int, std::size_t> fold_of_person;
  for (const int label : background_labels) fold_of_person.emplace(label, fold_of_person.size() % folds);

  Scores s;
  for (std::size_t f = 0; f < folds; ++f) {
    std::vector<LabelledFace> train, held_enrolled, held_background;
    std::set<int> classes;
    for (std::size_t i = 0; i < faces.size(); ++i) {
      if (plan.holding_out[i] == f) {
        held_enrolled.push_back(faces[i]);
      } else {
        train.push_back(faces[i]);
        classes.insert(faces[i].label);
      }
    }
    for (const auto& b : background) {
      if (fold_of_person.at(b.label) == f) {
        held_background.push_back(b);
      } else {
        train.push_back(b);
        classes.insert(b.label);
      }
    }
    if ((held_enrolled.empty() && held_background.empty()) || classes.size() < 2) continue;
    const auto model = train_classifier(params, train);
    const double u = model->distance_scale();
    for (const auto& h : held_enrolled) {
      const auto ds = model->distances(h.face);
      const auto own = std::find_if(ds.begin(), ds.end(), [&](const ClassDistance& d) { return d.label == h.label; });
      if (own != ds.end()) s.genuine.push_back(own->distance / u);
      s.impostor.push_back(impostor_score(ds, h.label, background_labels, u));
    }
    for (const auto& h : held_background) s.impostor.push_back(impostor_score(model->distances(h.face), std::nullopt, background_labels, u));
  }
  if (s.genuine.empty())
    throw std::invalid_argument("threshold calibration needs an enrolled person with at least two samples");

  std::vector<double> finite;
  std::copy_if(s.impostor.begin(), s.impostor.end(), std::back_inserter(finite), [](double d) { return std::isfinite(d); });
  // Refused impostors count against the cost balance's acceptance rate only through the cap:
  // leaving them out of the balance overstates the rate, which can only tighten the threshold.
  const double balanced = balanced_threshold(s.genuine, finite, params.threshold.stranger_cost);
  const double t = std::min(balanced, impostor_cap(s.impostor, params.threshold.max_stranger_accept));
  std::map<int, double> out;
  for (const auto& f : faces) out[f.label] = t * unit * params.threshold.margin;
  return out;
}

}  // namespace minder::core::recognize
