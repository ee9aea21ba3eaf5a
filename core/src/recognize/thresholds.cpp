#include <minder/core/recognize/dcv.hpp>
#include <minder/core/recognize/recognizer.hpp>

#include <algorithm>
#include <cmath>
#include <set>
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

std::vector<HeldOutDistance> held_out_distances(const RecognizerParams& params,
                                                const std::vector<LabelledFace>& faces, const FoldPlan& plan) {
  if (params.method == Method::dcv) {
    DcvTraining dcv = train_dcv(params.dcv, faces, &plan);
    if (dcv.held_out_derived) return std::move(dcv.held_out);
  }
  return held_out_by_retraining(params, faces, plan);
}

std::map<int, double> calibrate_thresholds(const RecognizerParams& params, const std::vector<LabelledFace>& faces,
                                           double unit) {
  return thresholds_from(params, faces, held_out_distances(params, faces, plan_folds(faces, params.threshold.max_folds)),
                         unit);
}

std::map<int, double> thresholds_from(const RecognizerParams& params, const std::vector<LabelledFace>& faces,
                                      const std::vector<HeldOutDistance>& held_out, double unit) {
  std::map<int, std::vector<double>> genuine, stranger;
  std::vector<double> all_genuine, all_stranger;
  for (const auto& h : held_out) {
    genuine[h.label].push_back(h.genuine);
    all_genuine.push_back(h.genuine);
    if (h.stranger) {
      stranger[h.stranger->label].push_back(h.stranger->distance);
      all_stranger.push_back(h.stranger->distance);
    }
  }
  if (all_genuine.empty())
    throw std::invalid_argument("threshold calibration needs a class with at least two samples");

  const double pooled = balanced_threshold(all_genuine, all_stranger, params.threshold.stranger_cost);
  const double w = std::clamp(params.threshold.class_weight, 0.0, 1.0);
  std::map<int, double> out;
  std::set<int> labels;
  for (const auto& f : faces) labels.insert(f.label);
  for (const int label : labels) {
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
