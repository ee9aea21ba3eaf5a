#include <minder/core/recognize/recognizer.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace minder::core::recognize {

double balanced_threshold(std::vector<double> genuine, std::vector<double> stranger,
                          double stranger_cost) {
  if (genuine.empty() && stranger.empty())
    throw std::invalid_argument("balanced_threshold: no distances");
  std::sort(genuine.begin(), genuine.end());
  std::sort(stranger.begin(), stranger.end());
  // Candidate thresholds: midway between consecutive distinct distances, and just outside.
  std::vector<double> all = genuine;
  all.insert(all.end(), stranger.begin(), stranger.end());
  std::sort(all.begin(), all.end());
  all.erase(std::unique(all.begin(), all.end()), all.end());
  std::vector<double> candidates{all.front() * 0.5};
  for (std::size_t i = 0; i + 1 < all.size(); ++i) candidates.push_back(0.5 * (all[i] + all[i + 1]));
  candidates.push_back(all.back() * 1.5);

  auto cost = [&](double t) {
    const double frr = genuine.empty() ? 0.0
        : static_cast<double>(genuine.end() - std::upper_bound(genuine.begin(), genuine.end(), t)) /
              static_cast<double>(genuine.size());
    const double far = stranger.empty() ? 0.0
        : static_cast<double>(std::upper_bound(stranger.begin(), stranger.end(), t) - stranger.begin()) /
              static_cast<double>(stranger.size());
    return frr + stranger_cost * far;
  };
  double best = cost(candidates.front());
  std::size_t first = 0, last = 0;  // the run of equally good candidates
  for (std::size_t i = 1; i < candidates.size(); ++i) {
    const double c = cost(candidates[i]);
    if (c < best - 1e-12) {
      best = c;
      first = last = i;
    } else if (std::abs(c - best) <= 1e-12 && last == i - 1) {
      last = i;
    }
  }
  return 0.5 * (candidates[first] + candidates[last]);
}

std::map<int, double> calibrate_thresholds(const RecognizerParams& params,
                                           const std::vector<LabelledFace>& faces, double unit) {
  std::map<int, std::vector<std::size_t>> by_label;
  for (std::size_t i = 0; i < faces.size(); ++i) by_label[faces[i].label].push_back(i);
  std::size_t largest = 0;
  for (const auto& [label, members] : by_label) largest = std::max(largest, members.size());
  const std::size_t folds =
      std::min<std::size_t>(largest, static_cast<std::size_t>(std::max(2, params.threshold.max_folds)));

  std::map<int, std::vector<double>> genuine, stranger;
  std::vector<double> all_genuine, all_stranger;
  for (std::size_t f = 0; f < folds; ++f) {
    std::vector<LabelledFace> train, held;
    for (const auto& [label, members] : by_label)
      for (std::size_t j = 0; j < members.size(); ++j)
        // A class always keeps at least one training sample, so its genuine distance exists.
        (members.size() > 1 && j % folds == f ? held : train).push_back(faces[members[j]]);
    if (held.empty()) continue;
    const auto classifier = train_classifier(params, train);
    const double fold_unit = classifier->distance_scale();
    for (const auto& h : held) {
      auto ds = classifier->distances(h.face);
      for (auto& d : ds) d.distance /= fold_unit;
      for (const auto& d : ds)
        if (d.label == h.label) {
          genuine[h.label].push_back(d.distance);
          all_genuine.push_back(d.distance);
          break;
        }
      for (const auto& d : ds)
        if (d.label != h.label) {
          stranger[d.label].push_back(d.distance);
          all_stranger.push_back(d.distance);
          break;
        }
    }
  }
  if (all_genuine.empty())
    throw std::invalid_argument("threshold calibration needs a class with at least two samples");

  const double pooled = balanced_threshold(all_genuine, all_stranger, params.threshold.stranger_cost);
  const double w = std::clamp(params.threshold.class_weight, 0.0, 1.0);
  std::map<int, double> out;
  for (const auto& [label, members] : by_label) {
    double t = pooled;
    const auto g = genuine.find(label);
    if (g != genuine.end() && w > 0) {
      const auto s = stranger.find(label);
      const double own = balanced_threshold(g->second, s == stranger.end() ? std::vector<double>{} : s->second,
                                            params.threshold.stranger_cost);
      t = std::pow(pooled, 1 - w) * std::pow(own, w);
    }
    out[label] = t * unit * params.threshold.margin;
  }
  return out;
}

}  // namespace minder::core::recognize
